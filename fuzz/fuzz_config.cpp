// libFuzzer harness: bytes -> io::parse_config(text, "fuzz.yaml"), which must
// return or throw InputError (anything else aborts), then the configuration is
// planned, a planned result checked against tests/invariants.hpp, and its ROS
// message written with the configuration's joint names (which may only be
// refused with an InputError). Every key of the configuration reaches the
// planner this way: path.segments and path.arcs with their tolerance, limits.jerk,
// limits.position, speed_limit, profiles by knot and by arc length, joints; the
// seeds in fuzz/corpus/config hold one of each.
//
// Planning is skipped for configurations that are valid but large by design
// (more than kMaxPlannedKnots knots, or jerk limits with more than 8 knots: the
// jerk method takes about 0.3 s per plan): those sizes are bounded and measured
// separately (docs/resources.md).
#include "invariants.hpp"

#include <twolink/io/config.hpp>
#include <twolink/io/joint_trajectory.hpp>
#include <twolink/planner.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using namespace twolink;

constexpr std::size_t kMaxPlannedKnots = 400;

[[noreturn]] void violation(const std::string& what, const std::string& text) {
  std::fprintf(stderr, "fuzz_config: %s\n--- configuration ---\n%s\n---\n", what.c_str(),
               text.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  io::Config config;
  try {
    // base_dir: a knots_file named by the input resolves inside a folder that does not exist.
    config = io::parse_config(text, "fuzz.yaml", "/nonexistent-twolink-fuzz");
  } catch (const InputError&) {
    return 0;
  } catch (const std::exception& e) {
    violation(std::string("parse_config threw something other than InputError: ") + e.what(), text);
  } catch (...) {
    violation("parse_config threw a non-std exception", text);
  }
  const auto& p = config.problem;
  if (p.knots.size() > kMaxPlannedKnots) return 0;
  if (p.geometry && p.geometry->length() > 0 && p.tolerance && *p.tolerance < 1e-7) return 0;
  if (p.limits.jerk && p.knots.size() > 8) return 0;

  static Planner planner;
  static Result result;
  Status status;
  try {
    status = planner.plan(p, config.method, result);
  } catch (const std::exception& e) {
    violation(std::string("Planner::plan threw: ") + e.what(), text);
  }
  if (!test::known_status(status.code)) violation("unknown status code", text);
  if (!test::planned(status.code)) return 0;
  if (const std::string what = test::check_plan(result); !what.empty())
    violation("invariant violated: " + what + "\n  status " + std::string(status.name()) + ": " +
                  status.message,
              text);
  if (test::has_motion(result)) {
    try {
      (void)io::joint_trajectory_yaml(result, config.joints);
    } catch (const InputError&) {
    } catch (const std::exception& e) {
      violation(std::string("joint_trajectory_yaml threw: ") + e.what(), text);
    }
  }
  // The output rate: at most 1e7 samples, else an InputError.
  try {
    if (result.duration * config.output.rate <= 2e4)
      (void)sample_times(result.duration, config.output.rate);
    else if (result.duration * config.output.rate > 1e7) {
      (void)sample_times(result.duration, config.output.rate);
      violation("sample_times accepted more than 1e7 samples", text);
    }
  } catch (const InputError&) {
  }
  return 0;
}
