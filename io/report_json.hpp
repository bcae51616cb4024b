// Internal to twolink_io: a method's report data (twolink/report.hpp) as JSON.
#pragma once

#include <twolink/report.hpp>

#include <nlohmann/json.hpp>

namespace twolink::io::detail {

inline nlohmann::json to_json(const ReportValue& v) {
  using nlohmann::json;
  struct Visit {
    json operator()(std::monostate) const { return nullptr; }
    json operator()(bool b) const { return b; }
    json operator()(std::int64_t i) const { return i; }
    json operator()(double d) const { return d; }
    json operator()(const std::string& s) const { return s; }
    json operator()(const ReportValue::Array& a) const {
      json out = json::array();
      for (const auto& e : a) out.push_back(to_json(e));
      return out;
    }
    json operator()(const ReportValue::Object& o) const {
      json out = json::object();
      for (const auto& [key, value] : o) out[key] = to_json(value);
      return out;
    }
  };
  return std::visit(Visit{}, v.value);
}

/// Sets target[key] for every entry of `object` (replacing what is there).
inline void merge(nlohmann::json& target, const ReportValue::Object& object) {
  for (const auto& [key, value] : object) target[key] = to_json(value);
}

}  // namespace twolink::io::detail
