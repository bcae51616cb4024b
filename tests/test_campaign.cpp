// Random campaign: many seeded random valid problems, each planned with both
// methods by one reused Planner per test, every result checked against the
// invariants of invariants.hpp (finite everywhere, maxima that bound a dense
// sampling, honest limit checks, the knots at their times, rest at both ends).
//
// Size and seed: TWOLINK_CASES (default 1000 problems, 2000 plans, a few
// seconds) and TWOLINK_SEED, as in test_optimal. A large run, e.g.
//   TWOLINK_CASES=100000 ./build/tests/test_campaign
// prints plans per second at the end; each failure names the case's seed.
//
// Besides knots: jerk-limited tasks (Campaign.JerkLimited) and geometric paths of
// lines and arcs refined to a tolerance, with both methods (Campaign.Geometric).
// Every plan has a time budget, TWOLINK_CASE_SECONDS (default 120 s, far above
// any bounded input): past it the plan is stopped through
// MethodOptions::stop_requested and the case fails naming its seed, and a plan
// that still runs at twice the budget (a loop without a check point) aborts
// the test, naming it. So an input without a bound fails CI instead of hanging it.
#include "invariants.hpp"

#include <twolink/dynamics.hpp>
#include <twolink/paper_arm.hpp>
#include <twolink/planner.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <numbers>
#include <random>
#include <string>
#include <thread>

namespace {

using namespace twolink;
using std::numbers::pi;

std::uint64_t env_or(const char* name, std::uint64_t fallback) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::strtoull(value, nullptr, 10) : fallback;
}

// A random arm, a random walk of the tip inside its annulus, random limits,
// sometimes torque limits above gravity at every knot, a profile, a cap.
struct Case {
  Problem problem;
  MethodOptions options;
};

Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  Case c;
  Problem& in = c.problem;
  in.arm = paper_arm();
  in.arm.l1 = uniform(0.2, 3.0);
  in.arm.l2 = uniform(0.2, 3.0);
  in.arm.lc1 = in.arm.l1 * uniform(0.1, 0.9);
  in.arm.lc2 = in.arm.l2 * uniform(0.1, 0.9);
  in.arm.m1 = log_uniform(0.1, 20.0);
  in.arm.m2 = log_uniform(0.1, 20.0);
  in.arm.ma = uniform(0.0, 5.0);
  in.arm.mb = uniform(0.0, 10.0);
  in.arm.I1 = unit(rng) < 0.5 ? 0.0 : log_uniform(1e-3, 1.0);
  in.arm.I2 = unit(rng) < 0.5 ? 0.0 : log_uniform(1e-3, 1.0);
  in.arm.g = unit(rng) < 0.2 ? 0.0 : 9.81;
  in.elbow = unit(rng) < 0.5 ? Elbow::positive : Elbow::negative;
  const double inner = std::abs(in.arm.l1 - in.arm.l2), outer = in.arm.l1 + in.arm.l2;
  const int knots = 2 + static_cast<int>(unit(rng) * 39.0);
  double w = uniform(0.1, 0.9), angle = uniform(-pi, pi);
  for (int k = 0; k < knots; ++k) {
    const double r = inner + (0.03 + 0.94 * w) * (outer - inner);
    in.knots.emplace_back(r * std::cos(angle), r * std::sin(angle));
    w = std::clamp(w + uniform(-0.1, 0.1), 0.0, 1.0);
    angle += uniform(0.01, 0.3) * (unit(rng) < 0.8 ? 1.0 : -1.0);
  }
  in.limits.velocity = Vec2(log_uniform(0.05, 5.0), log_uniform(0.05, 5.0));
  in.limits.acceleration = Vec2(log_uniform(0.05, 10.0), log_uniform(0.05, 10.0));
  if (unit(rng) < 0.3) {
    // Above the gravity torque at every knot, by a random margin.
    Vec2 g = Vec2::Zero();
    for (const Vec2& phi : inverse_kinematics(in.arm, in.knots, in.elbow)) {
      const auto d = dynamics_coefficients(in.arm, phi);
      g = g.cwiseMax(Vec2(std::abs(d.a14), std::abs(d.a24)) * in.arm.g);
    }
    in.limits.torque = Vec2(g[0] * uniform(1.05, 3.0) + uniform(0.5, 20.0),
                            g[1] * uniform(1.05, 3.0) + uniform(0.5, 20.0));
  }
  if (knots >= 3 && unit(rng) < 0.5) {
    SpeedProfile profile;
    profile.breakpoints.push_back({1, 0.0});
    for (int k = 2; k < knots; ++k)
      if (unit(rng) < 0.3) profile.breakpoints.push_back({k, log_uniform(0.02, 2.0)});
    profile.breakpoints.push_back({knots, 0.0});
    if (profile.breakpoints.size() > 2) in.profile = profile;
  }
  if (unit(rng) < 0.1) in.speed_limit = log_uniform(0.05, 2.0);
  PaperOptions& paper = c.options.paper;
  if (unit(rng) < 0.5) paper.tf = log_uniform(0.1, 100.0);
  paper.linear_scaling =
      unit(rng) < 0.5 ? LinearScalingVariant::tight : LinearScalingVariant::paper;
  paper.speed_fit.iterations = static_cast<int>(unit(rng) * 40.0);
  paper.enforce_limits = unit(rng) < 0.8;
  return c;
}

// Jerk limits on the natural scale a_j^2 / v_j of each joint, a few knots (the
// jerk-limited solve takes about 0.3 s a plan).
Case jerk_case(std::mt19937_64& rng) {
  Case c = random_case(rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  Problem& in = c.problem;
  const auto keep = static_cast<std::size_t>(2 + unit(rng) * 5.0);
  if (in.knots.size() > keep) in.knots.resize(keep);
  in.profile.reset();  // its knot numbers referred to the longer path
  const Vec2& v = in.limits.velocity;
  const Vec2& a = in.limits.acceleration;
  in.limits.jerk = Vec2(a[0] * a[0] / v[0] * log_uniform(0.5, 20.0),
                        a[1] * a[1] / v[1] * log_uniform(0.5, 20.0));
  c.options.method = Method::optimal;
  return c;
}

// A path of lines and arcs about the shoulder inside the arm's annulus, with a
// margin (a chord of at most 0.2 rad stays within it), corners included.
Case geometric_case(std::mt19937_64& rng) {
  Case c = random_case(rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  Problem& in = c.problem;
  const double inner = std::abs(in.arm.l1 - in.arm.l2), outer = in.arm.l1 + in.arm.l2;
  double w = uniform(0.2, 0.8), angle = uniform(-pi, pi);
  const auto at = [&](double ww, double th) {
    const double r = inner + (0.1 + 0.8 * ww) * (outer - inner);
    return Vec2(r * std::cos(th), r * std::sin(th));
  };
  const Vec2 start = at(w, angle);
  std::vector<SegmentSpec> segments;
  const int n = 1 + static_cast<int>(unit(rng) * 4.0);
  for (int k = 0; k < n; ++k) {
    if (unit(rng) < 0.4) {  // an arc about the shoulder: the radius stays
      const double sweep = uniform(5.0, 60.0) * (unit(rng) < 0.8 ? 1.0 : -1.0);
      segments.push_back(ArcAround{Vec2::Zero(), sweep});
      angle += sweep * pi / 180.0;
    } else {
      w = std::clamp(w + uniform(-0.2, 0.2), 0.0, 1.0);
      angle += uniform(0.02, 0.2) * (unit(rng) < 0.8 ? 1.0 : -1.0);
      segments.push_back(LineTo{at(w, angle)});
    }
  }
  in.geometry = GeometricPath::from_segments(start, segments);
  in.knots = in.geometry->knots();
  in.tolerance = log_uniform(1e-4, 1e-2);
  in.profile.reset();
  if (unit(rng) < 0.3) {
    ArcLengthProfile profile;
    const double length = in.geometry->length();
    profile.breakpoints = {
        {0.0, 0.0}, {length * uniform(0.2, 0.8), log_uniform(0.02, 1.0)}, {length, 0.0}};
    in.arc_length_profile = profile;
  }
  return c;
}

// Aborts the process when one plan runs past twice the budget: a loop that never
// reaches a check point of stop_requested. The reproduce line is printed first.
class Watchdog {
 public:
  explicit Watchdog(double budget) : budget_(budget), thread_([this] { watch(); }) {}
  ~Watchdog() {
    {
      const std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;
  void start(std::uint64_t seed) {
    const std::lock_guard lock(mutex_);
    seed_ = seed;
    since_ = std::chrono::steady_clock::now();
    running_ = true;
  }
  void stop() {
    const std::lock_guard lock(mutex_);
    running_ = false;
  }

 private:
  void watch() {
    std::unique_lock lock(mutex_);
    while (!done_) {
      wake_.wait_for(lock, std::chrono::milliseconds(200));
      const double ran =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - since_).count();
      if (running_ && ran > 2.0 * budget_) {
        std::fprintf(stderr,
                     "[campaign] a plan ran %.0f s without answering stop_requested: reproduce "
                     "with TWOLINK_SEED=%llu TWOLINK_CASES=1\n",
                     ran, static_cast<unsigned long long>(seed_));
        std::abort();
      }
    }
  }
  double budget_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false, running_ = false;
  std::uint64_t seed_ = 0;
  std::chrono::steady_clock::time_point since_;
  std::thread thread_;
};

double case_budget() {
  const char* value = std::getenv("TWOLINK_CASE_SECONDS");
  return value != nullptr ? std::strtod(value, nullptr) : 120.0;
}

// A clear refusal of valid but unplannable input: counted, not a failure.
bool refused_clearly(const Status& status) {
  return status.code == StatusCode::invalid_input &&
         (status.message.find("cannot follow speed_profile") != std::string::npos ||
          status.message.find("path.tolerance") != std::string::npos);
}

struct Tally {
  std::uint64_t plans = 0, planned = 0, infeasible = 0, limits_exceeded = 0;
};

using CaseMaker = Case (*)(std::mt19937_64&);

void run_campaign(Method method, const char* name, CaseMaker make = random_case,
                  std::uint64_t default_cases = 0, double min_planned = 0.75) {
  const std::uint64_t seed = env_or("TWOLINK_SEED", 20240811);
  const std::uint64_t cases = env_or(
      "TWOLINK_CASES", default_cases > 0 ? default_cases : (method == Method::paper ? 1000 : 100));
  const double budget = case_budget();
  Watchdog watchdog(budget);
  Planner planner;
  Result result;
  Tally tally;
  double planning = 0.0;  // [s] inside Planner::plan
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < cases; ++k) {
    std::mt19937_64 rng(seed + k);
    Case c = make(rng);
    c.options.method = method;
    SCOPED_TRACE("reproduce with TWOLINK_SEED=" + std::to_string(seed + k) + " TWOLINK_CASES=1");
    const auto t0 = std::chrono::steady_clock::now();
    c.options.stop_requested = [t0, budget] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > budget;
    };
    watchdog.start(seed + k);
    const Status status = planner.plan(c.problem, c.options, result);
    watchdog.stop();
    planning += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++tally.plans;
    ASSERT_NE(status.code, StatusCode::cancelled)
        << "the plan ran past its budget of " << budget << " s (TWOLINK_CASE_SECONDS)";
    ASSERT_TRUE(test::known_status(status.code));
    ASSERT_EQ(status.code, result.status.code);
    // Valid input: never invalid; infeasible only where torque limits bind.
    // Except a profile the paper's fit cannot follow within kMaxTf (a clear InputError).
    if (refused_clearly(status)) {
      ++tally.infeasible;
      continue;
    }
    ASSERT_NE(status.code, StatusCode::invalid_input) << status.message;
    if (status.code == StatusCode::infeasible) {
      EXPECT_TRUE(c.problem.limits.torque.has_value()) << status.message;
      ++tally.infeasible;
      continue;
    }
    ASSERT_TRUE(test::planned(status.code)) << status.name();
    if (!test::has_motion(result)) {  // a jerk-limited solve that returned no law
      ASSERT_EQ(status.code, StatusCode::not_converged);
      ASSERT_FALSE(status.message.empty());
      ++tally.infeasible;
      continue;
    }
    ++tally.planned;
    if (status.code == StatusCode::limits_exceeded) ++tally.limits_exceeded;
    const std::string what = test::check_plan(result);
    ASSERT_EQ(what, "") << status.name() << ": " << status.message;
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "[campaign %s] %llu plans (%llu planned, %llu limits_exceeded, %llu infeasible) in %.2f s:"
      " %.0f plans/s with the checks, %.0f plans/s planning alone\n",
      name, static_cast<unsigned long long>(tally.plans),
      static_cast<unsigned long long>(tally.planned),
      static_cast<unsigned long long>(tally.limits_exceeded),
      static_cast<unsigned long long>(tally.infeasible), total,
      static_cast<double>(tally.plans) / total, static_cast<double>(tally.plans) / planning);
  // Most random problems plan: a campaign that only ever fails proves nothing.
  EXPECT_GE(static_cast<double>(tally.planned), min_planned * static_cast<double>(tally.plans));
}

TEST(Campaign, PaperMethod) { run_campaign(Method::paper, "paper"); }

TEST(Campaign, OptimalMethod) { run_campaign(Method::optimal, "optimal"); }

TEST(Campaign, JerkLimited) { run_campaign(Method::optimal, "jerk-limited", jerk_case, 20); }

// The paper's evenly spaced knot times do not suit the unevenly spaced knots the
// refinement inserts: about 40 % of these paths end in a clear "cannot be met in
// 16 rounds" (the optimal method, timed by arc length, plans them all).
TEST(Campaign, GeometricPaper) {
  run_campaign(Method::paper, "geometric paper", geometric_case, 100, 0.5);
}

TEST(Campaign, GeometricOptimal) {
  run_campaign(Method::optimal, "geometric optimal", geometric_case, 50);
}

}  // namespace
