#include "app/scenario/limits.hpp"

#include <cstdio>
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

MaybeError check_utf8(std::string_view text, bool yaml) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < text.size(); ++column) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned lead = byte(i);
    // the sequence's length and the range of its second byte (Unicode 15, table 3-7)
    std::size_t length = 1;
    unsigned low = 0x80, high = 0xBF;
    if (lead < 0x80)
      length = 1;
    else if (lead >= 0xC2 && lead <= 0xDF)
      length = 2;
    else if (lead == 0xE0)
      length = 3, low = 0xA0;
    else if (lead == 0xED)
      length = 3, high = 0x9F;
    else if (lead >= 0xE1 && lead <= 0xEF)
      length = 3;
    else if (lead == 0xF0)
      length = 4, low = 0x90;
    else if (lead == 0xF4)
      length = 4, high = 0x8F;
    else if (lead >= 0xF1 && lead <= 0xF3)
      length = 4;
    else
      length = 0;
    bool ok = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; ok && k < length; ++k) {
      const unsigned b = byte(i + k);
      ok = k == 1 ? (b >= low && b <= high) : (b >= 0x80 && b <= 0xBF);
    }
    if (!ok) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", lead);
      return Error{"line " + std::to_string(line) + ", column " + std::to_string(column) +
                   ": byte " + hex + " is not UTF-8 (robosmc reads UTF-8 text)"};
    }
    // YAML 1.2 (5.1): no control character in a stream but tab, line feed, carriage return and
    // NEL; no U+FFFE, U+FFFF (yaml-cpp misreads some: a NUL byte swallows the next character)
    if (yaml) {
      unsigned cp = length == 1 ? lead : lead & (0x7Fu >> length);
      for (std::size_t k = 1; k < length; ++k) cp = (cp << 6) | (byte(i + k) & 0x3Fu);
      const bool control = (cp < 0x20 && cp != '\t' && cp != '\n' && cp != '\r') || cp == 0x7F ||
                           (cp >= 0x80 && cp <= 0x9F && cp != 0x85) || cp == 0xFFFE ||
                           cp == 0xFFFF;
      if (control) {
        char hex[12];
        std::snprintf(hex, sizeof hex, "U+%04X", cp);
        return Error{"line " + std::to_string(line) + ", column " + std::to_string(column) +
                     ": control character " + hex + " is not allowed in YAML text"};
      }
    }
    if (lead == '\n') ++line, column = 0;
    i += length;
  }
  return std::nullopt;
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
