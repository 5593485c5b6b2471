#!/usr/bin/env python3
# usage: scripts/windup_table.py OUT_DIR BAND [T_RELEASE]   (OUT_DIR: a `robosmc run` output folder)
# The windup table of one output folder: per run, after t_release (the saturation's end: the last
# sample at a torque limit, or a given time), the overshoot past the reference (against the sign
# of the error at t_release), the RMS error after t_release and the recovery time (the first time
# after which every |e_i| stays within `band`).
import csv, io, json, subprocess, sys, math
folder, band = sys.argv[1], float(sys.argv[2])
release = float(sys.argv[3]) if len(sys.argv) > 3 else None
summary = json.load(open(folder + '/summary.json'))
print('| run | max abs e after, rad | overshoot rad (per joint) | rms e after, rad | recovery s |')
print('|---|---|---|---|---|')
for run in summary['runs']:
    text = subprocess.run(['zstdcat', folder + '/' + run['timeseries']], capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(text)))
    n = summary['dof']
    t = [float(r['t']) for r in rows]
    e = [[float(r['e_%d' % (i + 1)]) for r in rows] for i in range(n)]
    tr = release
    if tr is None:  # the last sample with |tau| within 0.1 % of the largest |tau| of the joint
        tr = 0.0
        for i in range(n):
            tau = [abs(float(r['tau_%d' % (i + 1)])) for r in rows]
            m = max(tau)
            last = max((k for k, v in enumerate(tau) if v >= 0.999 * m), default=0)
            tr = max(tr, t[last])
    k0 = next(k for k, x in enumerate(t) if x >= tr)
    over, sq = [], 0.0
    mx = max(abs(e[i][k]) for i in range(n) for k in range(k0, len(t)))
    for i in range(n):
        sgn = math.copysign(1.0, e[i][k0]) if e[i][k0] != 0 else 1.0
        over.append(max(0.0, max(-sgn * x for x in e[i][k0:])))
        sq += sum(x * x for x in e[i][k0:])
    rms = math.sqrt(sq / (len(t) - k0))
    rec = None
    for k in range(len(t) - 1, k0 - 1, -1):
        if any(abs(e[i][k]) > band for i in range(n)):
            rec = t[k + 1] - tr if k + 1 < len(t) else float('inf')
            break
    if rec is None: rec = 0.0
    sat = run.get('metrics', {}).get('saturation_fraction', None)
    print('| %s | %.3g | %s | %.3g | %s |' % (run['controller'], mx, ', '.join('%.3g' % o for o in over), rms,
          'not within %g' % band if rec == float('inf') else '%.3f' % rec))
