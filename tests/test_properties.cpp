// Seeded random property tests over the whole pipeline. rapidcheck prints the
// seed of a failing case; reproduce or scale with e.g.
//   RC_PARAMS="seed=42 max_success=2000" ./test_properties
#include <twolink/paper_arm.hpp>
#include <twolink/twolink.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cfenv>
#include <cmath>
#include <numbers>

namespace {

using namespace twolink;

// Turns a NaN or a division by zero into SIGFPE while a property runs, so a
// silent NaN anywhere in the pipeline fails the test (UBSan does not catch floating-point trouble
// by default).
struct TrapFloatingPointErrors {
  TrapFloatingPointErrors() { feenableexcept(FE_INVALID | FE_DIVBYZERO); }
  ~TrapFloatingPointErrors() { fedisableexcept(FE_INVALID | FE_DIVBYZERO); }
};

// A random arm and a random reachable path: a walk in polar coordinates inside
// the annulus |l1 - l2| < r < l1 + l2, consecutive knots distinct.
struct RandomCase {
  Problem problem;
  MethodOptions options;
};

RandomCase random_input() {
  RandomCase c;
  Problem& in = c.problem;
  PaperOptions& paper = c.options.paper;
  in.arm = paper_arm();
  in.arm.l1 = *rc::gen::inRange(20, 300) / 100.0;
  in.arm.l2 = *rc::gen::inRange(20, 300) / 100.0;
  in.arm.mb = *rc::gen::inRange(0, 100) / 10.0;
  in.elbow = *rc::gen::element(Elbow::positive, Elbow::negative);
  const double inner = std::abs(in.arm.l1 - in.arm.l2), outer = in.arm.l1 + in.arm.l2;
  const int n = *rc::gen::inRange(2, 60);
  double w = *rc::gen::inRange(10, 90) / 100.0;
  double angle = *rc::gen::inRange(-314, 314) / 100.0;
  for (int i = 0; i < n; ++i) {
    const double r = inner + (0.05 + 0.9 * w) * (outer - inner);
    in.knots.emplace_back(r * std::cos(angle), r * std::sin(angle));
    w = std::clamp(w + *rc::gen::inRange(-10, 11) / 100.0, 0.0, 1.0);
    angle += *rc::gen::inRange(1, 30) / 100.0 * (*rc::gen::arbitrary<bool>() ? 1 : -1);
  }
  paper.tf = *rc::gen::inRange(1, 100);
  in.limits.velocity = {*rc::gen::inRange(5, 500) / 100.0, *rc::gen::inRange(5, 500) / 100.0};
  in.limits.acceleration = {*rc::gen::inRange(5, 500) / 100.0, *rc::gen::inRange(5, 500) / 100.0};
  paper.linear_scaling =
      *rc::gen::element(LinearScalingVariant::paper, LinearScalingVariant::tight);
  if (n >= 3 && *rc::gen::arbitrary<bool>()) {
    // Breakpoints: knot 1 and N at rest, a few interior knots at positive speeds.
    SpeedProfile p;
    p.breakpoints.push_back({1, 0.0});
    for (int k = 2; k < n; k += *rc::gen::inRange(1, 20))
      p.breakpoints.push_back({k, *rc::gen::inRange(1, 100) / 100.0});
    p.breakpoints.push_back({n, 0.0});
    in.profile = p;
    paper.speed_fit.iterations = *rc::gen::inRange(0, 20);
  }
  return c;
}

bool finite(const Vec2& v) { return std::isfinite(v[0]) && std::isfinite(v[1]); }

RC_GTEST_PROP(Pipeline, RandomInputsGiveFiniteResultsAndFeasibleScaling, ()) {
  const RandomCase c = random_input();
  const Problem& input = c.problem;
  const TrapFloatingPointErrors trap;
  const Result result = twolink::plan(input, c.options);
  const PaperDetails& plan = *result.details_as<PaperDetails>();

  // Linear scaling: every limit holds on the continuous scaled spline.
  constexpr double kSlack = 1e-9;
  const Vec2 v = plan.scaled.max_abs_velocity(), a = plan.scaled.max_abs_acceleration();
  for (int j = 0; j < 2; ++j) {
    RC_ASSERT(v[j] <= input.limits.velocity[j] * (1 + kSlack));
    RC_ASSERT(a[j] <= input.limits.acceleration[j] * (1 + kSlack));
  }
  // Every spline passes through every knot, and its tip through the knot's position.
  for (const JointTrajectory* traj : {&plan.initial, &plan.scaled, &plan.final}) {
    const auto& t = traj->knot_times();
    for (std::size_t i = 0; i < t.size(); ++i) {
      RC_ASSERT((traj->position(t[i]) - result.knot_angles[i]).norm() < 1e-9);
      RC_ASSERT((forward_kinematics(input.arm, traj->position(t[i])) - input.knots[i]).norm() <
                1e-9 * (input.arm.l1 + input.arm.l2));
    }
    // At rest at both ends (clamped): zero up to round-off, which grows with the
    // motion's speed and with knot times large against their intervals.
    const double rest = 1e-9 * (1.0 + traj->max_abs_velocity().maxCoeff());
    RC_ASSERT(traj->velocity(t.front()).norm() < rest);
    RC_ASSERT(traj->velocity(t.back()).norm() < rest);
  }
  // No NaN anywhere in the sampled result.
  const double rate = std::min(50.0, 20000.0 / result.duration);  // at most ~20k samples
  for (const auto& s : sample(result, rate)) {
    RC_ASSERT(finite(s.phi) && finite(s.dphi) && finite(s.ddphi) && finite(s.tau));
    RC_ASSERT(std::isfinite(s.speed));
    if (s.profile_speed) RC_ASSERT(std::isfinite(*s.profile_speed) && *s.profile_speed >= 0);
  }
  // Limits that always hold: the final motion is within them (enforce_limits).
  RC_ASSERT(result.checks.holds(LimitKind::velocity) &&
            result.checks.holds(LimitKind::acceleration));
  RC_ASSERT(result.status.code == StatusCode::ok);
  if (plan.speed_fit) {
    RC_ASSERT(std::isfinite(result.knot_speed_error->error_norm));
    for (const auto& it : plan.speed_fit->history)
      RC_ASSERT(std::isfinite(it.tf) && it.tf > 0 && std::isfinite(it.lambda_norm));
  }
}

RC_GTEST_PROP(SamplingProperty, StartsAtZeroEndsAtTfAndKeepsTheRate, ()) {
  const double tf = *rc::gen::inRange(1, 100000) / 1000.0;
  const double rate = *rc::gen::inRange(1, 2000) / 10.0;
  const auto t = sample_times(tf, rate);
  RC_ASSERT(t.front() == 0.0);
  RC_ASSERT(t.back() == tf);
  for (std::size_t i = 1; i + 1 < t.size(); ++i)
    RC_ASSERT(std::abs(t[i] - static_cast<double>(i) / rate) < 1e-12 * (1 + t[i]));
  RC_ASSERT(t.back() - t[t.size() - 2] <= 1.0 / rate * (1 + 1e-9));
  RC_ASSERT(t.back() > t[t.size() - 2]);
}

}  // namespace
