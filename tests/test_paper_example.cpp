// The paper's example (docs/method.md, the paper's example) against the figures of an
// independent implementation of the same method text, to round-off.
#include <twolink/io/csv.hpp>
#include <twolink/io/paper_example.hpp>

#include <twolink/twolink.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace twolink;

constexpr double kRelTime = 1e-9;  // lambda and tf: relative
constexpr double kRelNorm = 1e-7;  // norms and peaks: relative (reference has 9 digits)

void expect_rel(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << what;
}

struct IterationRef {
  int iteration;
  double tf, error_norm, lambda_norm;
};

struct ExampleRef {
  int knots;
  Vec2 initial_velocity, initial_acceleration;
  double lambda1, lambda2_paper, lambda2_tight, tf_paper;
  int selected;
  double final_tf, final_error_norm;
  Vec2 final_velocity, final_acceleration, final_torque_at_knots;
  std::vector<IterationRef> iterations;
};

// The independent implementation's figures for the paper's example (9 digits).
const ExampleRef kPaper61{61,
                          {0.399104943, 0.589041602},
                          {1.793366809, 3.778702696},
                          1.1780832032,
                          4.7233783699,
                          2.1733334696,
                          118.711446296,
                          30,
                          31.900296817,
                          0.005635029,
                          {0.305064474, 0.214038175},
                          {0.326677886, 0.183432465},
                          {130.130988, 71.652655},
                          {{0, 118.711446296, 0.734796770, 0.418554405},
                           {1, 64.970773710, 0.534797033, 0.504230935},
                           {2, 31.955997871, 0.040888530, 0.993567687},
                           {3, 31.950576953, 0.019737547, 0.997980514},
                           {4, 31.856001836, 0.012528694, 1.000497862},
                           {5, 31.907016061, 0.009108766, 0.999912036},
                           {6, 31.908590744, 0.007587685, 1.000043957},
                           {7, 31.916177171, 0.006976417, 0.999974969},
                           {30, 31.900296817, 0.005635029, 0.999989399}}};

const ExampleRef kPaper121{121,
                           {0.396194854, 0.632175590},
                           {3.587593323, 7.952869597},
                           1.2643511799,
                           9.9410869963,
                           3.1529489365,
                           249.846767009,
                           30,
                           32.109001556,
                           0.001523855,
                           {0.304087297, 0.209310997},
                           {0.358369319, 0.154928289},
                           {130.459931, 71.664036},
                           {{0, 249.846767009, 0.860455144, 0.265005318},
                            {1, 130.614164855, 0.756527353, 0.266506496},
                            {2, 38.269344433, 0.241851602, 0.840086858},
                            {3, 31.952358115, 0.014525205, 1.000627962},
                            {4, 32.054922358, 0.007946293, 1.000096037},
                            {5, 32.071151783, 0.006134711, 0.999922374},
                            {6, 32.069563077, 0.005085425, 1.000021660},
                            {7, 32.075370103, 0.004413088, 0.999974868},
                            {30, 32.109001556, 0.001523855, 0.999989163}}};

class PaperExample : public testing::TestWithParam<ExampleRef> {};

TEST_P(PaperExample, MatchesIndependentImplementation) {
  const ExampleRef& ref = GetParam();
  const auto config = io::paper_example_config(ref.knots);
  ASSERT_EQ(config.problem.knots.size(), static_cast<std::size_t>(ref.knots));
  const Result result = twolink::plan(config.problem, config.method);
  ASSERT_NE(result.details_as<PaperDetails>(), nullptr);
  const PaperDetails& plan = *result.details_as<PaperDetails>();

  for (int j = 0; j < 2; ++j) {
    expect_rel(plan.initial_peaks.max_velocity[j], ref.initial_velocity[j], kRelNorm,
               "initial phi'");
    expect_rel(plan.initial_peaks.max_acceleration[j], ref.initial_acceleration[j], kRelNorm,
               "initial phi''");
  }
  expect_rel(plan.linear.lambda1, ref.lambda1, kRelTime, "lambda1");
  expect_rel(plan.linear.lambda2, ref.lambda2_paper, kRelTime, "lambda2 (paper)");
  expect_rel(plan.scaled.duration(), ref.tf_paper, kRelTime, "tf after linear scaling");

  ASSERT_TRUE(plan.speed_fit.has_value());
  const auto& history = plan.speed_fit->history;
  ASSERT_EQ(history.size(), 31u);
  for (const auto& it : ref.iterations) {
    const auto& h = history[static_cast<std::size_t>(it.iteration)];
    EXPECT_EQ(h.iteration, it.iteration);
    expect_rel(h.tf, it.tf, kRelTime, "iteration tf");
    expect_rel(h.error_norm, it.error_norm, kRelNorm, "iteration error_norm");
    expect_rel(h.lambda_norm, it.lambda_norm, kRelNorm, "iteration lambda_norm");
  }
  EXPECT_EQ(plan.speed_fit->best_iteration, ref.selected);
  expect_rel(plan.final_peaks.tf, ref.final_tf, kRelTime, "final tf");
  expect_rel(result.knot_speed_error->error_norm, ref.final_error_norm, kRelNorm, "final error");
  Vec2 torque_at_knots = Vec2::Zero();
  for (std::size_t i = 0; i < result.knot_angles.size(); ++i) {
    const double t = plan.final.knot_times()[i];
    const Vec2 tau = inverse_dynamics(config.problem.arm, plan.final.position(t),
                                      plan.final.velocity(t), plan.final.acceleration(t));
    torque_at_knots = torque_at_knots.cwiseMax(tau.cwiseAbs());
  }
  for (int j = 0; j < 2; ++j) {
    expect_rel(plan.final_peaks.max_velocity[j], ref.final_velocity[j], kRelNorm, "final phi'");
    expect_rel(plan.final_peaks.max_acceleration[j], ref.final_acceleration[j], kRelNorm,
               "final phi''");
    expect_rel(torque_at_knots[j], ref.final_torque_at_knots[j], kRelNorm, "final torque");
  }
  EXPECT_TRUE(result.checks.all_hold());
  EXPECT_EQ(result.status.code, StatusCode::ok);
  EXPECT_EQ(plan.limit_rescale, 1.0);  // the example holds the limits after the fit
}

INSTANTIATE_TEST_SUITE_P(N, PaperExample, testing::Values(kPaper61, kPaper121),
                         [](const auto& p) { return "N" + std::to_string(p.param.knots); });

TEST(PaperExample, TightScalingFactorMatchesReference) {
  for (const auto* ref : {&kPaper61, &kPaper121}) {
    auto config = io::paper_example_config(ref->knots);
    config.method.paper.linear_scaling = LinearScalingVariant::tight;
    config.problem.profile.reset();
    const Result result = twolink::plan(config.problem, config.method);
    const PaperDetails& plan = *result.details_as<PaperDetails>();
    expect_rel(plan.linear.lambda2, ref->lambda2_tight, kRelTime, "lambda2 (tight)");
    if (ref->knots == 61) expect_rel(plan.final_peaks.tf, 54.621827694, kRelTime, "tf (tight)");
  }
}

// The arcs of paper-61.yaml and the knot list of knots-61.csv describe one path.
TEST(PaperExample, ArcsEqualTheKnotFile) {
  const auto from_arcs = io::paper_example_config(61).problem.knots;
  const auto from_csv = io::read_knots_csv(std::string(TWOLINK_TEST_DATA_DIR) + "/knots-61.csv");
  ASSERT_EQ(from_arcs.size(), from_csv.size());
  for (std::size_t i = 0; i < from_csv.size(); ++i)
    EXPECT_LT((from_arcs[i] - from_csv[i]).norm(), 1e-12) << "knot " << i + 1;
  EXPECT_NEAR(polyline_length(from_arcs), 7.60, 0.01);  // method.md section 7
}

}  // namespace
