#!/usr/bin/env bash
# Usage: scripts/report_load.sh [DIR]   (default: out)
# Opens every report page (report*.html) under DIR in headless Chromium, one at a time, and
# prints per page its size, the time from navigation start to the end of the load event (every
# figure is a data: URI, so it is loaded by then), the images shown, and Chromium's wall time
# (start-up included). Needs /usr/bin/chromium (Debian: chromium). The page is copied beside
# itself with a probe added, and the copy removed.
set -euo pipefail
dir=${1:-out}
chromium=/usr/bin/chromium
[[ -x $chromium ]] || { echo "report_load.sh: $chromium not found (Debian: chromium)" >&2; exit 2; }
[[ -d $dir ]] || { echo "report_load.sh: $dir: not a folder" >&2; exit 2; }
profile=$(mktemp -d)
copy=""
trap 'rm -rf "$profile"; [[ -z $copy ]] || rm -f "$copy"' EXIT
probe='<script>window.addEventListener("load",()=>{setTimeout(()=>{const t=performance.getEntriesByType("navigation")[0];const all=[...document.images];const shown=all.filter(i=>i.complete&&i.naturalWidth>0).length;const p=document.createElement("p");p.id="robosmc-load";p.textContent="load "+Math.round(t.loadEventEnd)+" ms, figures "+shown+" of "+all.length;document.body.appendChild(p);},0);});</script>'
printf '%-72s %9s %10s %12s %7s\n' page MB load_ms figures wall_s
worst=0
while IFS= read -r page; do
  copy="${page%.html}.load-probe.html"
  sed "s#</body>#${probe//&/\\&}</body>#" "$page" >"$copy"
  start=$(date +%s.%N)
  dom=$(timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" --dump-dom "file://$(realpath "$copy")" 2>/dev/null || true)
  wall=$(echo "$(date +%s.%N) - $start" | bc)
  rm -f "$copy"
  line=$(grep -o 'robosmc-load">[^<]*' <<<"$dom" | cut -d'>' -f2 || true)
  load=$(sed -n 's/^load \([0-9]*\) ms.*/\1/p' <<<"$line")
  figures=$(sed -n 's/.*figures \(.*\)/\1/p' <<<"$line")
  printf '%-72s %9.2f %10s %12s %7.1f\n' "$page" "$(echo "$(stat -c %s "$page") / 1000000" | bc -l)" \
    "${load:-?}" "${figures:-?}" "$wall"
  if [[ -n $load ]] && ((load > worst)); then worst=$load; fi
done < <(find "$dir" -name 'report*.html' ! -name '*.load-probe.html' | sort)
echo "slowest load event: $worst ms"
