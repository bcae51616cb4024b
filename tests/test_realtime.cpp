// What a control loop may call every cycle allocates nothing: Result::at_time into
// caller storage, inverse_dynamics for the feed-forward torque, forward_kinematics
// and tip_velocity for the tip, for a paper and an optimal result, at any time
// (inside the motion, at its breaks, before it and after it). A counting global
// operator new / delete (tests/support/counting_new.cpp) proves it. Planning
// again with the same Planner allocates for the Result's vectors: the count is
// printed, and must not grow from the second call to the third. Also the rule at
// the ends: before 0 and after the duration, the end position at rest.
#include "support/counting_new.hpp"

#include <twolink/io/paper_example.hpp>

#include <twolink/arm.hpp>
#include <twolink/dynamics.hpp>
#include <twolink/planner.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace {

using namespace twolink;
using test::allocations_of;

MethodOptions with_method(MethodOptions options, Method method) {
  options.method = method;
  return options;
}

// The paper's example (61 knots, its profile), planned with each method.
const io::Config& paper_config() {
  static const io::Config config = io::paper_example_config(61);
  return config;
}

Result plan_with(Method method) {
  return plan(paper_config().problem, with_method(paper_config().method, method));
}

// Times a loop meets: a 1 kHz grid from well before 0 to well after the duration,
// every break (where a derivative jumps) and just beside it, and the odd ones.
std::vector<double> loop_times(const Result& r) {
  std::vector<double> times;
  for (double t = -1.0; t <= r.duration + 1.0; t += 1e-3) times.push_back(t);
  for (double b : r.breaks())
    for (double t : {b, std::nextafter(b, -1e300), std::nextafter(b, 1e300)}) times.push_back(t);
  for (double t : {0.0, -0.0, r.duration, -1e300, 1e300, -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity()})
    times.push_back(t);
  return times;
}

class Realtime : public ::testing::TestWithParam<Method> {};

TEST_P(Realtime, AtTimeAndTheDynamicsAllocateNothing) {
  const Result r = plan_with(GetParam());
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const std::vector<double> times = loop_times(r);
  const ArmParams& arm = r.problem.arm;
  JointState state;       // caller storage, reused every cycle
  double checksum = 0.0;  // keeps the calls from being optimised away
  const long count = allocations_of([&] {
    for (double t : times) {
      r.at_time(t, state);
      const Vec2 tau = inverse_dynamics(arm, state.phi, state.dphi, state.ddphi);
      const Vec2 tip = forward_kinematics(arm, state.phi);
      const Vec2 tip_v = tip_velocity(arm, state.phi, state.dphi);
      checksum += tau.sum() + tip.sum() + tip_v.sum() + state.dddphi.sum();
    }
  });
  EXPECT_EQ(count, 0) << "allocations in " << times.size() << " cycles";
  EXPECT_TRUE(std::isfinite(checksum));
  std::printf("[ info     ] %s: %zu cycles of at_time + inverse_dynamics + forward_kinematics "
              "+ tip_velocity, %ld allocations\n",
              std::string(to_string(GetParam())).c_str(), times.size(), count);
}

// The allocator above counts: a vector's growth is seen (the test above is not
// vacuous).
TEST(CountingAllocator, SeesAVectorAllocate) {
  const long count = allocations_of([] {
    std::vector<double> v(1000, 1.0);
    EXPECT_EQ(v.size(), 1000u);
  });
  EXPECT_GE(count, 1);
}

// Planning again with the same Planner reuses its scratch memory; the Result's
// own vectors (knot times, the splines or the law, the history) are refilled. The
// count is reported, not bounded, except that it does not grow with repetition.
TEST_P(Realtime, PlanningAgainDoesNotAllocateMore) {
  const io::Config& config = paper_config();
  const MethodOptions options = with_method(config.method, GetParam());
  Planner planner;
  Result result;
  long counts[3] = {0, 0, 0};
  for (long& count : counts) {
    count = allocations_of([&] {
      const Status status = planner.plan(config.problem, options, result);
      EXPECT_TRUE(status.ok()) << status.message;
    });
  }
  EXPECT_LE(counts[2], counts[1]);
  std::printf("[ info     ] %s: Planner::plan allocations, calls 1, 2, 3: %ld, %ld, %ld\n",
              std::string(to_string(GetParam())).c_str(), counts[0], counts[1], counts[2]);
}

// Before 0 and after the duration the arm is at rest at an end: the end position,
// zero velocity, acceleration and jerk. At the duration the motion's own end.
TEST_P(Realtime, BeforeTheStartAndAfterTheEndTheArmRestsAtTheEnds) {
  const Result r = plan_with(GetParam());
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const JointState start = r.state(0.0), end = r.state(r.duration);
  // The motion's ends are the first and last knots, at rest.
  EXPECT_LT((start.phi - r.knot_angles.front()).norm(), 1e-9);
  EXPECT_LT((end.phi - r.knot_angles.back()).norm(), 1e-9);
  EXPECT_LT(start.dphi.norm(), 1e-12);
  EXPECT_LT(end.dphi.norm(), 1e-12);
  // A NaN time is no time: state() refuses it, at_time() passes the NaN on
  // (allocation-free, no throw in a control loop) so no real state is taken for it.
  EXPECT_THROW(r.state(std::numeric_limits<double>::quiet_NaN()), InputError);
  JointState nan_state;
  r.at_time(std::numeric_limits<double>::quiet_NaN(), nan_state);
  EXPECT_TRUE(nan_state.phi.array().isNaN().all() && nan_state.dphi.array().isNaN().all());
  for (double t : {-1e-9, -1.0, -1e300, -std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(t);
    const JointState s = r.state(t);
    EXPECT_EQ(s.phi, start.phi);
    EXPECT_EQ(s.dphi, Vec2::Zero());
    EXPECT_EQ(s.ddphi, Vec2::Zero());
    EXPECT_EQ(s.dddphi, Vec2::Zero());
  }
  for (double t : {std::nextafter(r.duration, 1e300), r.duration + 1e-9, r.duration + 1.0, 1e300,
                   std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(t);
    const JointState s = r.state(t);
    EXPECT_EQ(s.phi, end.phi);
    EXPECT_EQ(s.dphi, Vec2::Zero());
    EXPECT_EQ(s.ddphi, Vec2::Zero());
    EXPECT_EQ(s.dddphi, Vec2::Zero());
  }
  // state(duration) is the motion's end: the limit of the states just before it.
  const JointState before = r.state(std::nextafter(r.duration, 0.0));
  EXPECT_LT((before.phi - end.phi).norm(), 1e-9);
  EXPECT_LT((before.dphi - end.dphi).norm(), 1e-9);
  // And the same from at_time into caller storage holding an earlier state.
  JointState reused = r.state(0.5 * r.duration);
  r.at_time(r.duration + 1.0, reused);
  EXPECT_EQ(reused.phi, end.phi);
  EXPECT_EQ(reused.dphi, Vec2::Zero());
}

INSTANTIATE_TEST_SUITE_P(BothMethods, Realtime, ::testing::Values(Method::paper, Method::optimal),
                         [](const auto& param_info) {
                           return std::string(to_string(param_info.param));
                         });

}  // namespace
