// Internal to twolink_io: a method's report data (twolink/report.hpp) as JSON.
#pragma once

#include <twolink/arm.hpp>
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

/// The arm's parameters as JSON, keyed as the configuration's `arm` mapping.
inline nlohmann::json arm_json(const ArmParams& a) {
  return {{"l1", a.l1}, {"l2", a.l2}, {"lc1", a.lc1}, {"lc2", a.lc2}, {"m1", a.m1}, {"m2", a.m2},
          {"ma", a.ma}, {"mb", a.mb}, {"I1", a.I1},   {"I2", a.I2},   {"g", a.g}};
}

/// Sets target[key] for every entry of `object` (replacing what is there).
inline void merge(nlohmann::json& target, const ReportValue::Object& object) {
  for (const auto& [key, value] : object) target[key] = to_json(value);
}

}  // namespace twolink::io::detail
