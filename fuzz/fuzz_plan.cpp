// libFuzzer harness: bytes -> a Problem and MethodOptions, built directly
// (FuzzedDataProvider), planned by one reused Planner. Aborts when an
// exception escapes Planner::plan, the status is not one of the codes, or a
// planned result breaks an invariant of tests/invariants.hpp.
//
// The first byte picks the kind of task (Task below): plain knots; a geometric
// path of lines and arcs refined to a tolerance (0xFE), with a profile by arc
// length now and then; jerk limits (0xFF: about 0.3 s per input, so at most 6
// knots). A new kind of task (polylines, programs of moves) gets a byte and a
// decoder beside decode_segments.
#include "invariants.hpp"

#include <twolink/paper_arm.hpp>
#include <twolink/planner.hpp>

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <variant>
#include <vector>

namespace {

using namespace twolink;

// The decoded input, in C++ a regression test can paste.
std::string describe(const Problem& p, const MethodOptions& o) {
  std::string out;
  char buf[256];
  const auto add = [&](const char* fmt, auto... x) {
    std::snprintf(buf, sizeof buf, fmt, x...);
    out += buf;
  };
  const auto& a = p.arm;
  add("arm: l1 %.17g l2 %.17g lc1 %.17g lc2 %.17g m1 %.17g m2 %.17g ma %.17g mb %.17g I1 %.17g I2 "
      "%.17g g %.17g\n",
      a.l1, a.l2, a.lc1, a.lc2, a.m1, a.m2, a.ma, a.mb, a.I1, a.I2, a.g);
  add("elbow %d method %s\nknots:", static_cast<int>(p.elbow), o.method.name().c_str());
  for (const Vec2& k : p.knots) add(" {%.17g, %.17g},", k[0], k[1]);
  const auto& l = p.limits;
  add("\nvelocity %.17g %.17g acceleration %.17g %.17g\n", l.velocity[0], l.velocity[1],
      l.acceleration[0], l.acceleration[1]);
  if (l.torque) add("torque %.17g %.17g\n", (*l.torque)[0], (*l.torque)[1]);
  if (l.jerk) add("jerk %.17g %.17g\n", (*l.jerk)[0], (*l.jerk)[1]);
  if (l.position)
    add("position %.17g %.17g %.17g %.17g\n", (*l.position)[0][0], (*l.position)[0][1],
        (*l.position)[1][0], (*l.position)[1][1]);
  if (p.profile) {
    out += "profile:";
    for (const auto& b : p.profile->breakpoints) add(" {%d, %.17g},", b.knot, b.speed);
    out += "\n";
  }
  if (p.speed_limit) add("speed_limit %.17g\n", *p.speed_limit);
  add("paper: tf %.17g variant %d iterations %d enforce %d; optimal: min_stages %d refine %d "
      "refinements %d\n",
      o.paper.tf.value_or(-1.0), static_cast<int>(o.paper.linear_scaling),
      o.paper.speed_fit.iterations, static_cast<int>(o.paper.enforce_limits), o.optimal.min_stages,
      o.optimal.refine_factor, o.optimal.max_refinements);
  return out;
}

enum class Task { knots, segments, jerk };

Task task_of(std::uint8_t first) {
  if (first == 0xFF) return Task::jerk;
  if (first == 0xFE) return Task::segments;
  return Task::knots;
}

std::vector<SegmentSpec> g_segments;  // for describe()

std::string describe_segments() {
  std::string out;
  char buf[160];
  for (const auto& spec : g_segments) {
    if (const auto* line = std::get_if<LineTo>(&spec))
      std::snprintf(buf, sizeof buf, " LineTo{{%.17g, %.17g}},", line->to[0], line->to[1]);
    else
      std::snprintf(buf, sizeof buf, " ArcAround{{%.17g, %.17g}, %.17g},",
                    std::get<ArcAround>(spec).center[0], std::get<ArcAround>(spec).center[1],
                    std::get<ArcAround>(spec).sweep_deg);
    out += buf;
  }
  return out.empty() ? out : "segments:" + out + "\n";
}

const Problem* g_problem = nullptr;
const MethodOptions* g_options = nullptr;

[[noreturn]] void violation(const std::string& what, const Status& status) {
  std::fprintf(stderr, "fuzz_plan: invariant violated: %s\n  status %s: %s\n%s", what.c_str(),
               std::string(status.name()).c_str(), status.message.c_str(),
               g_problem ? (describe(*g_problem, *g_options) + describe_segments()).c_str() : "");
  std::abort();
}

// A value in [lo, hi] spread logarithmically (lo > 0), or, in wild mode, any
// double the bytes spell (negative, zero, huge, inf, NaN): the validation
// must reject what it cannot plan.
double log_range(FuzzedDataProvider& in, double lo, double hi, bool wild) {
  if (wild && in.ConsumeIntegralInRange<int>(0, 7) == 0) {
    switch (in.ConsumeIntegralInRange<int>(0, 5)) {
      case 0: return 0.0;
      case 1: return -hi;
      case 2: return std::numeric_limits<double>::infinity();
      case 3: return std::numeric_limits<double>::quiet_NaN();
      case 4: return in.ConsumeFloatingPoint<double>();
      default: return hi * 1e6;
    }
  }
  const double u = in.ConsumeProbability<double>();
  return lo * std::pow(hi / lo, u);
}

Problem decode_problem(FuzzedDataProvider& in, bool wild, int max_knots) {
  Problem p;
  p.arm = paper_arm();
  p.arm.l1 = log_range(in, 0.05, 5.0, wild);
  p.arm.l2 = log_range(in, 0.05, 5.0, wild);
  p.arm.lc1 = p.arm.l1 * in.ConsumeProbability<double>();
  p.arm.lc2 = p.arm.l2 * in.ConsumeProbability<double>();
  p.arm.m1 = log_range(in, 0.01, 100.0, wild);
  p.arm.m2 = log_range(in, 0.01, 100.0, wild);
  p.arm.ma = in.ConsumeBool() ? log_range(in, 0.01, 100.0, wild) : 0.0;
  p.arm.mb = in.ConsumeBool() ? log_range(in, 0.01, 100.0, wild) : 0.0;
  p.arm.I1 = in.ConsumeBool() ? log_range(in, 1e-4, 10.0, wild) : 0.0;
  p.arm.I2 = in.ConsumeBool() ? log_range(in, 1e-4, 10.0, wild) : 0.0;
  p.arm.g = in.ConsumeBool() ? 9.81 : in.ConsumeFloatingPointInRange<double>(-20.0, 20.0);
  switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0: p.elbow = Elbow::positive; break;
    case 1: p.elbow = Elbow::negative; break;
    default: p.elbow = Elbow::automatic; break;
  }

  // Knots: a walk in polar coordinates in the annulus |l1 - l2| <= r <= l1 + l2
  // (ends included: the singular poses), steps that may be zero (a repeated knot)
  // or reverse the path.
  const int n = in.ConsumeIntegralInRange<int>(2, max_knots);
  const double l1 = std::isfinite(p.arm.l1) ? std::abs(p.arm.l1) : 1.0;
  const double l2 = std::isfinite(p.arm.l2) ? std::abs(p.arm.l2) : 1.0;
  const double inner = std::abs(l1 - l2), outer = l1 + l2;
  double w = in.ConsumeProbability<double>();
  double angle = in.ConsumeFloatingPointInRange<double>(-std::numbers::pi, std::numbers::pi);
  for (int k = 0; k < n; ++k) {
    // w slightly beyond [0, 1] now and then: a knot just out of reach.
    const double r = inner + w * (outer - inner);
    p.knots.emplace_back(r * std::cos(angle), r * std::sin(angle));
    w = std::clamp(w + in.ConsumeFloatingPointInRange<double>(-0.2, 0.2), -0.001, 1.001);
    angle += in.ConsumeFloatingPointInRange<double>(-0.5, 0.5);
  }

  p.limits.velocity = {log_range(in, 1e-3, 1e3, wild), log_range(in, 1e-3, 1e3, wild)};
  p.limits.acceleration = {log_range(in, 1e-3, 1e4, wild), log_range(in, 1e-3, 1e4, wild)};
  if (in.ConsumeBool()) {
    // Torque limits near the gravity torque at the first knot: sometimes enough to
    // move, sometimes not even to hold the arm at rest.
    const double scale =
        std::abs(p.arm.g) * (p.arm.m1 * l1 + (p.arm.m2 + p.arm.ma + p.arm.mb) * outer) + 1.0;
    p.limits.torque =
        Vec2(scale * log_range(in, 0.05, 20.0, wild), scale * log_range(in, 0.05, 20.0, wild));
  }
  if (in.ConsumeBool()) {
    const double lo1 = in.ConsumeFloatingPointInRange<double>(-7.0, 1.0);
    const double lo2 = in.ConsumeFloatingPointInRange<double>(-4.0, 1.0);
    p.limits.position =
        std::array<Vec2, 2>{Vec2(lo1, lo1 + in.ConsumeFloatingPointInRange<double>(0.0, 12.0)),
                            Vec2(lo2, lo2 + in.ConsumeFloatingPointInRange<double>(0.0, 7.0))};
  }
  if (n >= 3 && in.ConsumeBool()) {
    SpeedProfile profile;
    profile.breakpoints.push_back({1, 0.0});
    for (int k = 2; k < n; k += in.ConsumeIntegralInRange<int>(1, 8))
      profile.breakpoints.push_back({k, log_range(in, 1e-3, 10.0, wild)});
    profile.breakpoints.push_back({n, 0.0});
    p.profile = profile;
  }
  if (in.ConsumeIntegralInRange<int>(0, 7) == 0) p.speed_limit = log_range(in, 1e-3, 10.0, wild);
  return p;
}

// The decoded knots become the ends of lines, or of arcs about a centre near the
// shoulder; the path must be valid GeometricPath input or the input is skipped.
// The knot profile goes (its knot numbers referred to the walk), one by arc
// length may come.
bool decode_segments(FuzzedDataProvider& in, bool wild, Problem& p) {
  g_segments.clear();
  for (std::size_t k = 1; k < p.knots.size(); ++k) {
    if (in.ConsumeIntegralInRange<int>(0, 2) == 0) {
      const Vec2 center(in.ConsumeFloatingPointInRange<double>(-0.2, 0.2),
                        in.ConsumeFloatingPointInRange<double>(-0.2, 0.2));
      g_segments.push_back(
          ArcAround{center, in.ConsumeFloatingPointInRange<double>(-120.0, 120.0)});
    } else {
      g_segments.push_back(LineTo{p.knots[k]});
    }
  }
  try {
    p.geometry = GeometricPath::from_segments(p.knots.front(), g_segments);
  } catch (const InputError&) {
    return false;
  }
  p.knots = p.geometry->knots();
  p.tolerance = log_range(in, 1e-8, 1e-1, wild);
  p.profile.reset();
  if (in.ConsumeBool()) {
    const double length = p.geometry->length();
    ArcLengthProfile profile;
    profile.breakpoints = {
        {0.0, 0.0},
        {length * in.ConsumeProbability<double>(), log_range(in, 1e-3, 5.0, wild)},
        {length, 0.0}};
    p.arc_length_profile = profile;
  }
  return true;
}

MethodOptions decode_options(FuzzedDataProvider& in, bool wild) {
  MethodOptions o;
  o.method = in.ConsumeBool() ? Method::paper : Method::optimal;
  if (in.ConsumeBool()) o.paper.tf = log_range(in, 1e-3, 1e4, wild);
  o.paper.linear_scaling =
      in.ConsumeBool() ? LinearScalingVariant::tight : LinearScalingVariant::paper;
  o.paper.speed_fit.iterations = in.ConsumeIntegralInRange<int>(wild ? -1 : 0, 60);
  if (in.ConsumeBool()) {
    o.paper.speed_fit.first_clamp = {in.ConsumeFloatingPointInRange<double>(0.05, 1.0),
                                     in.ConsumeFloatingPointInRange<double>(1.0, 5.0)};
    o.paper.speed_fit.clamp = {in.ConsumeFloatingPointInRange<double>(0.05, 1.0),
                               in.ConsumeFloatingPointInRange<double>(1.0, 10.0)};
    o.paper.speed_fit.plateau = in.ConsumeFloatingPointInRange<double>(0.0, 1.0);
  }
  o.paper.enforce_limits = in.ConsumeBool();
  o.optimal.min_stages = in.ConsumeIntegralInRange<int>(wild ? 0 : 1, 2000);
  o.optimal.refine_factor = in.ConsumeIntegralInRange<int>(1, 16);
  o.optimal.max_refinements = in.ConsumeIntegralInRange<int>(0, 8);
  return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const Task task = task_of(data[0]);
  const bool jerk = task == Task::jerk;
  FuzzedDataProvider in(data + 1, size - 1);
  const bool wild = in.ConsumeIntegralInRange<int>(0, 3) == 0;
  g_segments.clear();
  Problem input = decode_problem(in, wild, jerk ? 6 : task == Task::segments ? 8 : 40);
  if (task == Task::segments && !decode_segments(in, wild, input)) return 0;
  MethodOptions options = decode_options(in, wild);
  if (jerk) {
    input.limits.jerk = Vec2(log_range(in, 1e-2, 1e4, wild), log_range(in, 1e-2, 1e4, wild));
    options.method = Method::optimal;
  }

  g_problem = &input;
  g_options = &options;
  static Planner planner;
  static Result result;
  Status status;
  try {
    status = planner.plan(input, options, result);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_plan: Planner::plan threw: %s\n", e.what());
    std::abort();
  }
  if (!test::known_status(status.code)) violation("unknown status code", status);
  if (status.code != result.status.code)
    violation("returned status differs from result.status", status);
  if (status.code == StatusCode::invalid_input || status.code == StatusCode::infeasible) {
    if (status.message.empty()) violation("a failure without a message", status);
    return 0;
  }
  if (!test::planned(status.code)) return 0;
  if (status.code == StatusCode::not_converged && !test::has_motion(result)) {
    if (status.message.empty()) violation("no motion and no message", status);
    return 0;
  }
  if (const std::string what = test::check_plan(result); !what.empty()) violation(what, status);
  return 0;
}
