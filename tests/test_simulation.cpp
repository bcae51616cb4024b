// The tracking simulation: the integrator's own checks (exact tracking with the
// planned arm and feed-forward, continuous and at 1 kHz; energy of the uncontrolled
// arm under gravity), saturation, quantisation and a payload mismatch.
#include <twolink/io/config.hpp>

#include <twolink/dynamics.hpp>
#include <twolink/simulation.hpp>
#include <twolink/twolink.hpp>

#include "support/input_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace twolink;

io::Config vertical_lift() {
  return io::load_config_file(std::string(TWOLINK_SOURCE_DIR) +
                              "/examples/vertical-lift/vertical-lift.yaml");
}

SimulationOptions options_for(const Result& r, double rate) {
  SimulationOptions o;
  o.real_arm = r.problem.arm;
  o.planned_arm = r.problem.arm;
  o.duration = r.duration;
  o.rate = rate;
  o.gains = critically_damped_gains(r.problem.arm, r.state(0.0).phi, 30.0);
  o.torque_limit = r.problem.limits.torque;
  return o;
}

class Simulation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const io::Config c = vertical_lift();
    result_ = new Result(plan(c.problem, c.method));
  }
  static void TearDownTestSuite() { delete result_; }
  static const Result& result() { return *result_; }

 private:
  static inline Result* result_ = nullptr;
};

TEST_F(Simulation, ContinuousControllerWithThePlannedArmTracksExactly) {
  ASSERT_TRUE(result().status.ok()) << result().status.message;
  const SimulationResult s = simulate(reference_of(result()), options_for(result(), 0.0));
  std::printf("  continuous: max tip error %.2e m, joint %.2e rad\n", s.max_tip_error,
              s.max_joint_error.maxCoeff());
  EXPECT_LT(s.max_tip_error, 1e-6);
  EXPECT_EQ(s.saturated_cycles, 0u);
}

TEST_F(Simulation, OneKilohertzControllerWithThePlannedArmStaysWithinATenthOfAMillimetre) {
  const SimulationResult s = simulate(reference_of(result()), options_for(result(), 1000.0));
  std::printf("  1 kHz: max tip error %.2e m, path distance %.2e m, %zu cycles\n", s.max_tip_error,
              s.max_path_distance, s.cycles);
  EXPECT_LT(s.max_tip_error, 1e-4);
  EXPECT_LE(s.max_path_distance, s.max_tip_error + 1e-15);
  EXPECT_EQ(s.cycles, sample_times(result().duration, 1000.0).size());
  EXPECT_DOUBLE_EQ(s.samples.back().t, result().duration);
  // Not trivially exact: a zero-order hold leaves some error.
  EXPECT_GT(s.max_tip_error, 1e-9);
}

TEST_F(Simulation, UncontrolledArmUnderGravityKeepsItsEnergy) {
  // kp = kd = 0, no feed-forward: the double pendulum falls freely from the plan's start.
  SimulationOptions o = options_for(result(), 0.0);
  o.gains = {};
  o.feedforward = false;
  o.torque_limit.reset();
  o.duration = 10.0;
  o.continuous_output_rate = 100.0;
  const SimulationResult s = simulate(reference_of(result()), o);
  const ArmParams& arm = o.real_arm;
  const auto energy = [&](const SimulationSample& x) {
    return kinetic_energy(arm, x.phi, x.dphi) + potential_energy(arm, x.phi);
  };
  const double e0 = energy(s.samples.front());
  double drift = 0.0, kinetic_max = 0.0;
  for (const auto& x : s.samples) {
    drift = std::max(drift, std::abs(energy(x) - e0));
    kinetic_max = std::max(kinetic_max, kinetic_energy(arm, x.phi, x.dphi));
  }
  // Relative to the energy that moves: the largest kinetic energy reached.
  std::printf("  10 s free fall: energy drift %.2e J of %.3f J kinetic\n", drift, kinetic_max);
  EXPECT_GT(kinetic_max, 1.0);  // it did fall
  EXPECT_LT(drift / kinetic_max, 1e-8);
}

TEST_F(Simulation, HeavierRealPayloadGivesALargerError) {
  double previous = 0.0;
  for (double mb : {2.0, 3.0, 4.0, 5.0}) {
    SimulationOptions o = options_for(result(), 1000.0);
    o.real_arm.mb = mb;
    const SimulationResult s = simulate(reference_of(result()), o);
    std::printf("  real payload %.1f kg: max tip error %.3e m, saturated %zu of %zu cycles\n", mb,
                s.max_tip_error, s.saturated_cycles, s.cycles);
    EXPECT_GT(s.max_tip_error, previous) << mb;
    previous = s.max_tip_error;
  }
}

TEST_F(Simulation, TorquesSaturateAtTheLimits) {
  SimulationOptions o = options_for(result(), 1000.0);
  o.real_arm.mb = 6.0;
  const SimulationResult s = simulate(reference_of(result()), o);
  EXPECT_GT(s.saturated_cycles, 0u);
  for (const auto& x : s.samples)
    for (int j = 0; j < 2; ++j) {
      EXPECT_LE(std::abs(x.tau_applied[j]), (*o.torque_limit)[j]);
      if (std::abs(x.tau_cmd[j]) <= (*o.torque_limit)[j]) {
        EXPECT_EQ(x.tau_applied[j], x.tau_cmd[j]);
      }
    }
}

TEST_F(Simulation, EncoderQuantisationAddsError) {
  SimulationOptions o = options_for(result(), 1000.0);
  const double exact = simulate(reference_of(result()), o).max_joint_error.maxCoeff();
  o.encoder_resolution = 2.0 * M_PI / 4096.0;  // a 12-bit encoder
  const double coarse = simulate(reference_of(result()), o).max_joint_error.maxCoeff();
  std::printf("  12-bit encoder: joint error %.2e rad (exact %.2e)\n", coarse, exact);
  EXPECT_GT(coarse, 10.0 * exact);
}

TEST(SimulationInput, InvalidOptionsNameTheItem) {
  const io::Config c = vertical_lift();
  const Result r = plan(c.problem, c.method);
  SimulationOptions o = options_for(r, 1000.0);
  o.rate = -1.0;
  EXPECT_THAT(test::input_error_message([&] { simulate(reference_of(r), o); }),
              ::testing::HasSubstr("simulate.rate must be 0 (continuous)"));
  o = options_for(r, 1000.0);
  o.gains.kd[1] = -2.0;
  EXPECT_THAT(test::input_error_message([&] { simulate(reference_of(r), o); }),
              ::testing::HasSubstr("simulate.kd[1] must be finite and >= 0"));
  EXPECT_THAT(test::input_error_message([&] {
                critically_damped_gains(r.problem.arm, {0, 1}, 0);
              }),
              ::testing::HasSubstr("simulate.bandwidth must be positive"));
}

}  // namespace
