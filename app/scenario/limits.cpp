#include "app/scenario/limits.hpp"

#include <fstream>

#include "app/scenario/yaml_node.hpp"  // ScenarioError

namespace robosmc::app {

std::string read_input_file(const std::string& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the " + std::string(what));
  // one byte past the limit tells a file at the limit from a longer one
  std::string bytes(kMaxInputBytes + 1, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (in.bad()) throw ScenarioError(path + ": cannot read the " + std::string(what));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (bytes.size() > kMaxInputBytes)
    throw ScenarioError(path + ": the " + std::string(what) + " is larger than the limit of " +
                        std::to_string(kMaxInputBytes >> 20) +
                        " MiB on files robosmc reads (kMaxInputBytes, app/scenario/limits.hpp)");
  return bytes;
}

MaybeError check_file_name(const std::string& name, std::string_view names) {
  const std::string quoted = "'" + name + "'";
  const std::string it = " (it names " + std::string(names) + ")";
  if (name.empty()) return Error{"must not be empty" + it};
  if (name.size() > kMaxNameLength)
    return Error{"'" + name.substr(0, 20) + "…' is " + std::to_string(name.size()) +
                 " characters long, more than the limit of " + std::to_string(kMaxNameLength) + it};
  for (const char c : name) {
    if (c == '/' || c == '\\') return Error{quoted + " must not contain '" + c + "'" + it};
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return Error{"the name must not contain control characters" + it};
  }
  if (name == "." || name == "..") return Error{quoted + " is not a name" + it};
  return std::nullopt;
}

std::string over_the_limit(long limit, std::string_view key) {
  const std::string k(key);
  return "over the limit of " + std::to_string(limit) + " (limits." + k +
         "; raise it with the scenario key limits: {" + k + ": N} or --set limits." + k + "=N)";
}

}  // namespace robosmc::app
