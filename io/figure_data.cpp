#include <twolink/io/figure_data.hpp>

#include <twolink/io/plan_folder.hpp>

#include "report_json.hpp"

#include <twolink/dynamics.hpp>
#include <twolink/version.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace twolink::io {

namespace {

using nlohmann::json;

json pair(const Vec2& v) { return json::array({v[0], v[1]}); }

// plan.json: what the figures need beyond summary.json. `initial`, `scaled` and
// `speed_fit` are null where the method has no such stage.
json plan_json_of(const Result& r, const MethodReport& report, double rate) {
  const Problem& in = r.problem;
  const auto& a = in.arm;
  json j;
  j["figure_data_version"] = plan_folder::kFigureDataVersion;
  j["twolink_version"] = kVersion;
  j["method"] = std::string(to_string(r.method));
  j["arm"] = detail::arm_json(a);
  j["elbow"] = in.elbow == Elbow::positive ? "positive" : "negative";
  j["knot_count"] = in.knots.size();
  j["rate"] = rate;
  j["limits"] = {{"velocity", pair(in.limits.velocity)},
                 {"acceleration", pair(in.limits.acceleration)},
                 {"torque", in.limits.torque ? pair(*in.limits.torque) : json(nullptr)}};
  j["initial"] = nullptr;
  j["scaled"] = nullptr;
  j["speed_fit"] = nullptr;
  j["final"] = {{"tf", r.duration}, {"knot_times", r.knot_times}};
  if (in.profile) {
    json bps = json::array();
    for (const auto& bp : in.profile->breakpoints) {
      const auto k = static_cast<std::size_t>(bp.knot - 1);
      bps.push_back({{"knot", bp.knot}, {"speed", bp.speed}, {"t_final", r.knot_times[k]}});
    }
    j["profile"] = {{"breakpoints", bps}};
  } else {
    j["profile"] = nullptr;
  }
  // The method's stages, and its own view of the profile where it has one.
  detail::merge(j, report.figures);
  return j;
}

}  // namespace

std::string plan_json(const Result& result, double rate) {
  return plan_json(result, method_entry(result.method).report(result, rate), rate);
}

std::string plan_json(const Result& result, const MethodReport& report, double rate) {
  return plan_json_of(result, report, rate).dump(2) + "\n";
}

}  // namespace twolink::io
