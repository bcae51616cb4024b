#include <twolink/io/method_comparison.hpp>

#include <twolink/paper_arm.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace twolink::io {

namespace {

constexpr double kDenseRate = 1000.0;         // [Hz] for profile and path deviations
constexpr int kReferencePointsPerKnot = 100;  // polyline points per knot interval

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double w = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + w * ab)).norm();
}

// Largest distance of the points from the polyline. Both run along the path in
// the same direction, so each point is searched near where the previous one was.
double max_distance(const std::vector<Vec2>& points, const std::vector<Vec2>& polyline) {
  constexpr std::size_t kWindow = 400;  // segments either side of the last match
  double worst = 0.0;
  std::size_t cursor = 0;
  for (const Vec2& p : points) {
    const std::size_t lo = cursor > kWindow ? cursor - kWindow : 0;
    const std::size_t hi = std::min(polyline.size() - 1, cursor + kWindow);
    double best = 1e300;
    for (std::size_t i = lo; i < hi; ++i) {
      const double d = distance_to_segment(p, polyline[i], polyline[i + 1]);
      if (d < best) {
        best = d;
        cursor = i;
      }
    }
    worst = std::max(worst, best);
  }
  return worst;
}

// The tip path of phi(u) for u over [u0, u1] at `count` evenly spaced points.
std::vector<Vec2> tip_polyline(const ArmParams& arm, const std::function<Vec2(double)>& phi,
                               double u0, double u1, std::size_t count) {
  std::vector<Vec2> out(count);
  for (std::size_t k = 0; k < count; ++k)
    out[k] = forward_kinematics(
        arm, phi(u0 + (u1 - u0) * static_cast<double>(k) / static_cast<double>(count - 1)));
  return out;
}

}  // namespace

Problem path_h_problem(int knots) {
  std::vector<Vec2> tips;
  for (int k = 0; k < knots; ++k) {
    const double theta = std::numbers::pi * k / (knots - 1);
    tips.emplace_back(2.0 * std::cos(theta), 1.0 + std::sin(theta));
  }
  return paper_problem(std::move(tips));
}

double path_h_lower_bound() {
  // Joint 1 turns by the angle between the end poses at VL1 with AL1 ramps.
  const Problem in = path_h_problem(2);
  const auto phi = inverse_kinematics(in.arm, in.knots, in.elbow);
  const double distance = std::abs(phi[1][0] - phi[0][0]);
  const double v = in.limits.velocity[0], a = in.limits.acceleration[0];
  return distance / v + v / a;
}

MethodMetrics measure(const Result& r) {
  const Problem& input = r.problem;
  MethodMetrics m;
  const MethodEntry& entry = method_entry(r.method);
  m.method = r.method.name();
  // A method's linear scaling variant names its column (the paper's: tight or as printed).
  const ReportValue options = entry.report_options(r.options);
  for (const auto& [key, value] : std::get<ReportValue::Object>(options.value))
    if (key == "linear_scaling") m.method += " (" + std::get<std::string>(value.value) + ")";
  m.duration = r.duration;
  m.velocity_ratio = r.checks.velocity_ratio;
  m.acceleration_ratio = r.checks.acceleration_ratio;
  m.max_torque = r.max_torque();
  const auto samples = sample(r, kDenseRate);
  if (r.knot_speed_error) {
    m.error_norm = r.knot_speed_error->error_norm;
    double worst = 0.0;
    for (const auto& s : samples) worst = std::max(worst, std::abs(s.speed - *s.profile_speed));
    m.max_profile_deviation = worst;
  }
  // The planned geometric path: the method's own before retiming (the paper's
  // initial spline: retiming moves the spline between knots), else the motion's phi(s).
  const MethodReport report = entry.report(r, kDenseRate);
  const auto& path = report.planned_path[0].x().empty() ? r.motion.path : report.planned_path;
  const std::size_t points = kReferencePointsPerKnot * (input.knots.size() - 1) + 1;
  const std::vector<Vec2> reference = tip_polyline(
      input.arm, [&](double s) { return Vec2(path[0](s), path[1](s)); }, path[0].x().front(),
      path[0].x().back(), points);
  std::vector<Vec2> tips;
  tips.reserve(samples.size());
  for (const auto& s : samples) tips.push_back(s.tip);
  m.max_path_deviation = max_distance(tips, reference);
  return m;
}

}  // namespace twolink::io
