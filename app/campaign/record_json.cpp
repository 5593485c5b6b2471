#include "app/campaign/record_json.hpp"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "app/scenario/limits.hpp"  // check_utf8

namespace robosmc::app {
namespace {

using nlohmann::json;

// ---- writing --------------------------------------------------------------------------------

json number(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

json text(const std::string& s) {
  if (!check_utf8(s)) return s;  // UTF-8 (RFC 3629): as it is
  static const char* digits = "0123456789abcdef";
  std::string hex;
  for (unsigned char c : s) {
    hex += digits[c >> 4];
    hex += digits[c & 15];
  }
  return {{"hex", hex}};
}

// ---- reading --------------------------------------------------------------------------------

[[noreturn]] void malformed(const std::string& what) {
  throw RecordsError("a run record in JSON: " + what);
}

double number_of(const json& j, const char* what) {
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (j.is_number()) return j.get<double>();
  if (j == "inf") return std::numeric_limits<double>::infinity();
  if (j == "-inf") return -std::numeric_limits<double>::infinity();
  malformed(std::string(what) + ": expected a number, null, \"inf\" or \"-inf\"");
}

std::string text_of(const json& j, const char* what) {
  if (j.is_string()) return j.get<std::string>();
  if (!j.is_object() || !j.contains("hex") || !j["hex"].is_string())
    malformed(std::string(what) + ": expected a string or {\"hex\": …}");
  const std::string hex = j["hex"];
  auto nibble = [&](char c) -> unsigned {
    if (c >= '0' && c <= '9') return static_cast<unsigned>(c - '0');
    if (c >= 'a' && c <= 'f') return static_cast<unsigned>(c - 'a' + 10);
    malformed(std::string(what) + ": not a hex digit '" + c + "'");
  };
  if (hex.size() % 2) malformed(std::string(what) + ": an odd number of hex digits");
  std::string out;
  for (std::size_t i = 0; i < hex.size(); i += 2)
    out += static_cast<char>(nibble(hex[i]) << 4 | nibble(hex[i + 1]));
  return out;
}

}  // namespace

std::string record_to_json(const RunRecord& r) {
  json dims = json::array();
  for (const DimensionValue& d : r.dimensions)
    dims.push_back({text(d.key), text(d.label), number(d.value)});
  json controllers = json::array();
  for (const ControllerRecord& c : r.controllers) {
    json metrics = json::array();
    for (const MetricValue& m : c.metrics)
      metrics.push_back({text(m.metric), m.joint, number(m.value)});
    controllers.push_back({{"controller", text(c.controller)},
                           {"status", text(c.status)},
                           {"message", text(c.message)},
                           {"seconds", number(c.seconds)},
                           {"metrics", std::move(metrics)}});
  }
  const json j = {{"run", r.run},
                  {"grid_point", r.grid_point},
                  {"draw", r.draw},
                  {"seed", r.seed},
                  {"status", text(r.status)},
                  {"message", text(r.message)},
                  {"parameters", text(r.parameters)},
                  {"dimensions", std::move(dims)},
                  {"controllers", std::move(controllers)},
                  {"load_seconds", number(r.load_seconds)}};
  return j.dump();
}

RunRecord record_from_json(const std::string& s) {
  RunRecord r;
  try {
    const json j = json::parse(s);
    r.run = j.at("run").get<std::uint64_t>();
    r.grid_point = j.at("grid_point").get<std::uint64_t>();
    r.draw = j.at("draw").get<std::uint64_t>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.status = text_of(j.at("status"), "status");
    r.message = text_of(j.at("message"), "message");
    r.parameters = text_of(j.at("parameters"), "parameters");
    r.load_seconds = number_of(j.at("load_seconds"), "load_seconds");
    for (const json& d : j.at("dimensions")) {
      if (!d.is_array() || d.size() != 3) malformed("a dimension: expected [key, label, value]");
      r.dimensions.push_back({text_of(d[0], "a dimension's key"),
                              text_of(d[1], "a dimension's label"),
                              number_of(d[2], "a dimension's value")});
    }
    for (const json& c : j.at("controllers")) {
      ControllerRecord cr{text_of(c.at("controller"), "controller"),
                          text_of(c.at("status"), "a controller's status"),
                          text_of(c.at("message"), "a controller's message"),
                          {},
                          number_of(c.at("seconds"), "seconds")};
      for (const json& m : c.at("metrics")) {
        if (!m.is_array() || m.size() != 3 || !m[1].is_number_integer())
          malformed("a metric: expected [metric, joint, value]");
        cr.metrics.push_back({text_of(m[0], "a metric's name"), m[1].get<int>(),
                              number_of(m[2], "a metric's value")});
      }
      r.controllers.push_back(std::move(cr));
    }
  } catch (const json::exception& e) {
    malformed(e.what());
  }
  return r;
}

}  // namespace robosmc::app
