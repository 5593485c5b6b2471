// The CSV readers of `robosmc fracdiff` and `robosmc differentiate` on arbitrary input: exit
// status 0 or 2 (with a message), never an exception, a crash, a sanitizer report or a hang. The
// first byte picks the command and its options (each memory kind, order and discretization), so
// every reader path is fuzzed; the rest is the CSV.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "app/cli/differentiate_command.hpp"
#include "app/cli/fracdiff_command.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace robosmc::app;
  if (size == 0) return 0;
  const unsigned pick = data[0];
  std::istringstream in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  std::ostringstream out, err;
  int status = 0;
  if (pick & 1u) {
    FracdiffOptions o;
    o.order = (pick & 2u) ? 0.5 : -0.7;  // a derivative and an integral
    o.step = 1e-3;
    o.memory = (pick & 4u)   ? FracdiffOptions::Memory::fast
               : (pick & 8u) ? FracdiffOptions::Memory::terms
                             : FracdiffOptions::Memory::full;
    o.terms = 20;
    o.caputo = (pick & 16u) != 0;
    status = run_fracdiff(o, in, out, err);
  } else {
    DifferentiateOptions o;
    o.order = 1 + static_cast<int>((pick >> 1) & 3u);  // 1 to 4
    o.lipschitz = 10.0;
    o.explicit_euler = (pick & 8u) != 0;
    o.literal = (pick & 16u) != 0;
    if (pick & 32u) o.step = 1e-3;
    status = run_differentiate(o, in, out, err);
  }
  if (status != 0 && status != 2) std::abort();
  if (status == 2 && err.str().empty()) std::abort();  // exit 2 always says why
  return 0;
}
