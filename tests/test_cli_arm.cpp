// `twolink check` and `twolink simulate` on a written plan folder, end to end.
#include "support/cli_fixture.hpp"

#include <gtest/gtest.h>

namespace {

using namespace twolink::test::cli;

std::string lift_config() {
  return read_text(std::string(TWOLINK_SOURCE_DIR) + "/examples/vertical-lift/vertical-lift.yaml");
}

TEST_F(Cli, CheckReEvaluatesAWrittenPlanWithoutReplanning) {
  ASSERT_EQ(plan(config(lift_config()), {"--quiet"}).code, 0);
  const auto dir = out().string();
  // As planned: every limit holds.
  const Result same = run({"check", dir});
  EXPECT_EQ(same.code, 0) << same.out << same.err;
  EXPECT_TRUE(contains(same.out, "limits hold")) << same.out;
  // A heavier payload breaks the shoulder's torque limit: exit 3, named.
  const Result heavy = run({"check", dir, "--set", "arm.mb=5"});
  EXPECT_EQ(heavy.code, 3) << heavy.out << heavy.err;
  EXPECT_TRUE(contains(heavy.out, "torque of joint 1")) << heavy.out;
  EXPECT_TRUE(contains(heavy.out, "payload       5 kg (planned 2 kg)")) << heavy.out;
  // A lower limit: exit 3; --json prints summary.json with the re-evaluated maxima.
  const Result json_run = run({"check", dir, "--set", "limits.torque=[90, 10]", "--json"});
  EXPECT_EQ(json_run.code, 3);
  const json s = json::parse(json_run.out);
  EXPECT_EQ(s["limits"]["torque"][1].get<double>(), 10.0);
  EXPECT_FALSE(s["final"]["limits_ok"].get<bool>());
  EXPECT_GT(s["final"]["torque_ratio"][1].get<double>(), 1.0);
  EXPECT_EQ(s["check"]["arm"]["mb"].get<double>(), 2.0);
  // Bad input: exit 2 with the key named, nothing printed on stdout.
  const Result bad = run({"check", dir, "--set", "arm.zz=1"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.err, "unknown key 'arm.zz'")) << bad.err;
  EXPECT_EQ(run({"check", dir, "--set", "arm.mb=-1"}).code, 2);
  EXPECT_EQ(run({"check", (out() / "missing").string()}).code, 2);
}

TEST_F(Cli, APayloadRangeIsPlannedReportedAndReCheckedAtBothEnds) {
  std::string yaml = lift_config();
  yaml.replace(yaml.find("mb: 2.0"), 7, "mb: [0.0, 5.0]");
  const Result planned = plan(config(yaml), {});
  ASSERT_EQ(planned.code, 0) << planned.err;
  EXPECT_TRUE(contains(planned.out, "at 0 kg")) << planned.out;
  EXPECT_TRUE(contains(planned.out, "at 5 kg")) << planned.out;
  const json s = read_json(out() / "summary.json");
  EXPECT_EQ(s["payload_range"], json::array({0.0, 5.0}));
  ASSERT_EQ(s["final"]["max_torque_at_payload"].size(), 2U);
  const auto dir = out().string();
  // `check` takes the planned range, both ends; a wider one breaks a limit.
  const Result same = run({"check", dir});
  EXPECT_EQ(same.code, 0) << same.out << same.err;
  const Result wider = run({"check", dir, "--set", "arm.mb=[0, 8]", "--json"});
  EXPECT_EQ(wider.code, 3) << wider.out << wider.err;
  const json w = json::parse(wider.out);
  EXPECT_EQ(w["payload_range"], json::array({0.0, 8.0}));
  EXPECT_EQ(w["final"]["max_torque_at_payload"][1]["payload"].get<double>(), 8.0);
  const Result text = run({"check", dir, "--set", "arm.mb=[0, 8]"});
  EXPECT_TRUE(contains(text.out, "payload       [0, 8] kg (planned [0, 5] kg)")) << text.out;
  // One payload inside the range holds; a reversed range is exit 2.
  EXPECT_EQ(run({"check", dir, "--set", "arm.mb=3"}).code, 0);
  const Result bad = run({"check", dir, "--set", "arm.mb=[5, 1]"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.err, "lightest <= heaviest")) << bad.err;
}

TEST_F(Cli, SimulateWritesItsFilesBesideThePlanOrIntoAFolder) {
  ASSERT_EQ(plan(config(lift_config()), {"--quiet"}).code, 0);
  const auto dir = out().string();
  const Result r = run({"simulate", dir, "--set", "arm.mb=3", "--set", "simulate.rate=500"});
  ASSERT_EQ(r.code, 0) << r.err;
  const Csv csv = read_csv(out() / "simulation.csv");
  EXPECT_EQ(csv.header, "t,phi1,phi2,dphi1,dphi2,tau1_cmd,tau2_cmd,tau1_applied,tau2_applied,y,z,"
                        "path_distance,e1,e2");
  const json s = read_json(out() / "simulation.json");
  EXPECT_EQ(s["simulate"]["arm"]["mb"].get<double>(), 3.0);
  EXPECT_EQ(s["simulate"]["rate"].get<double>(), 500.0);
  EXPECT_EQ(csv.rows.size(), s["cycles"].get<std::size_t>());
  EXPECT_GT(s["max_path_distance"].get<double>(), 1e-3);  // 1 kg more than planned
  // The plan folder is still a plan folder (plot, check read it).
  EXPECT_EQ(run({"check", dir}).code, 0);
  // -o OUT: a folder of its own; bad keys are exit 2 and write nothing.
  const auto other = (out().parent_path() / "sim").string();
  EXPECT_EQ(run({"simulate", dir, "-o", other}).code, 0);
  EXPECT_TRUE(std::filesystem::exists(other + "/simulation.json"));
  const Result bad =
      run({"simulate", dir, "--set", "bandwidth=30", "--set", "kp=[1, 1]", "-o", other + "2"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.err, "takes bandwidth or kp and kd, not both")) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(other + "2"));
}

}  // namespace
