#include "path_refinement.hpp"

#include <twolink/arm.hpp>

#include "check.hpp"
#include "peak_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace twolink::detail {

namespace {

// A profile breakpoint this close to a knot [m of arc length] takes that knot
// instead of a new one a hair away (which would make the splines stiff there).
constexpr double kSameKnot = 1e-9;
// Samples per knot interval for the deviation, before the peaks are refined: at
// least kIntervalSamples, one per kDeviationSampleAngle of joint motion, at most
// kMaxIntervalSamples (the result's maxima sample their pieces alike).
constexpr int kIntervalSamples = 32;
constexpr double kDeviationSampleAngle = 0.02;  // [rad]
constexpr int kMaxIntervalSamples = 1 << 14;
// An interval within this many of its own lengths of a corner is "at" it.
constexpr double kNearCorner = 4.0;

// By reference: a copy of the splines per evaluation made a refinement round
// O(N^2) (minutes at 4000 knots).
Vec2 cubic_point(const CubicSpline& joint1, const CubicSpline& joint2, std::size_t piece,
                 double x) {
  Vec2 phi;
  const std::array<const CubicSpline*, 2> splines = {&joint1, &joint2};
  for (std::size_t j = 0; j < 2; ++j) {
    const auto& c = splines[j]->coefficients()[piece];
    const double u = x - splines[j]->x()[piece];
    phi[static_cast<Eigen::Index>(j)] = ((c[0] * u + c[1]) * u + c[2]) * u + c[3];
  }
  return phi;
}

std::string point_text(const Vec2& p) { return "(y=" + num(p[0]) + ", z=" + num(p[1]) + ")"; }

}  // namespace

Problem with_knot_profile(const Problem& problem) {
  if (!problem.arc_length_profile) return problem;
  Problem p = problem;
  p.arc_length_profile.reset();
  const auto& bp = problem.arc_length_profile->breakpoints;
  std::vector<int> knot_of(bp.size());
  if (p.geometry) {
    const GeometricPath& g = *p.geometry;
    validate(*problem.arc_length_profile, g.length());
    std::vector<double> sigma = g.knot_arc_lengths();
    std::vector<Vec2> knots = p.knots;
    for (std::size_t b = 0; b < bp.size(); ++b) {
      const double a = b + 1 == bp.size() ? g.length() : bp[b].arc_length;
      auto k =
          static_cast<std::size_t>(std::lower_bound(sigma.begin(), sigma.end(), a) - sigma.begin());
      if (k < sigma.size() && sigma[k] - a <= kSameKnot) {
      } else if (k > 0 && a - sigma[k - 1] <= kSameKnot) {
        --k;
      } else {
        sigma.insert(sigma.begin() + static_cast<std::ptrdiff_t>(k), a);
        knots.insert(knots.begin() + static_cast<std::ptrdiff_t>(k), g.point(a));
      }
      knot_of[b] = static_cast<int>(k);
    }
    p.knots = knots;
    p.geometry->set_knots(std::move(knots), std::move(sigma));
  } else {
    std::vector<double> chord(p.knots.size(), 0.0);
    for (std::size_t k = 1; k < p.knots.size(); ++k)
      chord[k] = chord[k - 1] + (p.knots[k] - p.knots[k - 1]).norm();
    validate(*problem.arc_length_profile, chord.back());
    for (std::size_t b = 0; b < bp.size(); ++b) {
      const auto it = std::lower_bound(chord.begin(), chord.end(), bp[b].arc_length);
      auto k = static_cast<std::size_t>(it - chord.begin());
      if (k == chord.size() ||
          (k > 0 && bp[b].arc_length - chord[k - 1] < chord[k] - bp[b].arc_length))
        --k;
      if (b + 1 == bp.size()) k = chord.size() - 1;
      knot_of[b] = static_cast<int>(k);
    }
  }
  SpeedProfile profile;
  for (std::size_t b = 0; b < bp.size(); ++b) {
    if (b > 0 && knot_of[b] == knot_of[b - 1])
      throw InputError("speed_profile.arc_length[" + std::to_string(b - 1) + "] and [" +
                       std::to_string(b) + "] (arc lengths " + num(bp[b - 1].arc_length) + " and " +
                       num(bp[b].arc_length) + " m) fall on the same knot " +
                       std::to_string(knot_of[b] + 1) + ": give the path more knots");
    profile.breakpoints.push_back({knot_of[b] + 1, bp[b].speed});
  }
  p.profile = std::move(profile);
  return p;
}

void validate_tolerance(const Problem& problem) {
  if (!problem.geometry || !problem.tolerance) return;
  const double reach = problem.arm.l1 + problem.arm.l2;
  const double floor = kMinRelativeTolerance * reach;
  if (*problem.tolerance >= floor) return;
  throw InputError("path.tolerance " + num(*problem.tolerance) + " m is below " + num(floor) +
                   " m, " + num(kMinRelativeTolerance) + " of the arm's reach l1 + l2 = " +
                   num(reach) + " m: deviations that small are round-off; raise path.tolerance");
}

Vec2 interval_tip(const Result& result, std::size_t interval, double r) {
  // The motion's path has its breakpoints at the knots, whatever the method.
  const auto& path = result.motion.path;
  const auto& s = path[0].x();
  const double x = s[interval] + r * (s[interval + 1] - s[interval]);
  return forward_kinematics(result.problem.arm, cubic_point(path[0], path[1], interval, x));
}

namespace {

// The joint motion over piece i of a spline [rad]: max |phi'| on it (a quadratic's
// ends and vertex) times its length, a bound on how far it turns.
double piece_turn(const CubicSpline& spline, std::size_t i) {
  const auto& c = spline.coefficients()[i];
  const double h = spline.x()[i + 1] - spline.x()[i];
  const auto d1 = [&](double u) { return std::abs((3.0 * c[0] * u + 2.0 * c[1]) * u + c[2]); };
  double top = std::max(d1(0.0), d1(h));
  if (c[0] != 0.0) {
    const double vertex = -c[1] / (3.0 * c[0]);
    if (vertex > 0.0 && vertex < h) top = std::max(top, d1(vertex));
  }
  return top * h;
}

double interval_turn(const Result& result, std::size_t interval) {
  const auto& path = result.motion.path;
  return std::max(piece_turn(path[0], interval), piece_turn(path[1], interval));
}

}  // namespace

double interval_deviation(const Result& result, const GeometricPath& geometry,
                          std::size_t interval) {
  const auto f = [&](double r) { return geometry.distance(interval_tip(result, interval, r)); };
  // At least kIntervalSamples, and one sample per kDeviationSampleAngle of joint
  // motion: an interval the speed fit stretched (4000 s against a few seconds
  // elsewhere) sweeps far, and its deviation peak hid between 33 samples (10 %).
  const double wanted = std::ceil(interval_turn(result, interval) / kDeviationSampleAngle);
  // A NaN turn takes the most samples (casting NaN to an integer is undefined).
  const auto n =
      static_cast<std::size_t>(std::isnan(wanted) ? double{kMaxIntervalSamples}
                                                  : std::clamp(wanted, double{kIntervalSamples},
                                                               double{kMaxIntervalSamples}));
  std::vector<double> r(n + 1), value(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    r[k] = static_cast<double>(k) / static_cast<double>(n);
    value[k] = f(r[k]);
  }
  return refine_sampled_peaks(f, r, value) * (1.0 + kDeviationMargin);
}

namespace {

[[noreturn]] void fail(const Problem& p, const std::vector<double>& sigma, std::size_t worst,
                       double deviation, const std::string& why) {
  const GeometricPath& g = *p.geometry;
  const double a = sigma[worst], b = sigma[worst + 1];
  std::string msg = "path.tolerance " + num(*p.tolerance) + " m cannot be met " + why +
                    ": the planned tip path is " + num(deviation) +
                    " m from the path between knots " + std::to_string(worst + 1) + " and " +
                    std::to_string(worst + 2) + " (arc length " + num(a) + " to " + num(b) +
                    " m, near " + point_text(g.point(0.5 * (a + b))) + ")";
  for (double c : g.corners()) {
    if (std::abs(c - std::clamp(c, a, b)) > kNearCorner * (b - a)) continue;
    msg += ", at the corner at arc length " + num(c) + " m " + point_text(g.point(c)) +
           ", which the joint splines round off: make the corner an arc, or raise path.tolerance";
    break;
  }
  throw InputError(msg);
}

}  // namespace

void plan_on_geometry(const Problem& problem, const PlanMethod& plan_method,
                      const std::function<void(const Result&)>& check_round, Result& result) {
  Problem p = problem;
  std::vector<double> sigma = p.geometry->knot_arc_lengths();
  std::vector<double> deviation;
  for (int round = 0;; ++round) {
    plan_method(p, result);
    result.path_refinements = round;
    if (result.status.code == StatusCode::infeasible) return;
    check_round(result);
    deviation.resize(sigma.size() - 1);
    for (std::size_t i = 0; i < deviation.size(); ++i)
      deviation[i] = interval_deviation(result, *p.geometry, i);
    const auto worst_it = std::max_element(deviation.begin(), deviation.end());
    const auto worst = static_cast<std::size_t>(worst_it - deviation.begin());
    result.max_path_deviation = *worst_it;
    if (!p.tolerance || *worst_it <= *p.tolerance) return;
    if (round == kMaxRounds)
      fail(p, sigma, worst, *worst_it,
           "in " + std::to_string(kMaxRounds) + " rounds of knot insertion");
    // Halve every interval beyond the tolerance.
    std::vector<double> new_sigma;
    std::vector<Vec2> new_knots;
    std::vector<int> new_index(sigma.size());
    for (std::size_t k = 0; k < sigma.size(); ++k) {
      if (k > 0 && deviation[k - 1] > *p.tolerance) {
        const double mid = 0.5 * (sigma[k - 1] + sigma[k]);
        new_sigma.push_back(mid);
        new_knots.push_back(p.geometry->point(mid));
      }
      new_index[k] = static_cast<int>(new_sigma.size());
      new_sigma.push_back(sigma[k]);
      new_knots.push_back(p.knots[k]);
    }
    if (new_sigma.size() > kMaxKnots)
      fail(p, sigma, worst, *worst_it, "within " + std::to_string(kMaxKnots) + " knots");
    if (p.profile)
      for (auto& b : p.profile->breakpoints)
        b.knot = new_index[static_cast<std::size_t>(b.knot - 1)] + 1;
    sigma = new_sigma;
    p.knots = new_knots;
    p.geometry->set_knots(std::move(new_knots), std::move(new_sigma));
  }
}

}  // namespace twolink::detail
