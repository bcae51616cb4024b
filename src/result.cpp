#include <twolink/arm.hpp>
#include <twolink/dynamics.hpp>
#include <twolink/result.hpp>

#include "check.hpp"
#include "limit_checks.hpp"
#include "path_refinement.hpp"
#include "peak_search.hpp"

#include <algorithm>
#include <cmath>

namespace twolink {

namespace {

// The largest |f_j| over the continuous motion: each piece sampled at
// kPieceSamples + 1 points (its own polynomial at both ends, so both sides of a
// jump count), then every local peak that can reach the largest sample refined
// by Brent's method (the others cannot raise the maximum). The
// result is widened by kPeakMargin so that round-off in a dense sampling can
// never find more.
constexpr int kPieceSamples = 8;
constexpr double kPeakMargin = 1e-12;  // relative
// Samples of a piece: at least kPieceSamples, and more where the arm turns far
// on it, since gravity torques have a peak per fraction of a radian of motion
// (a long, slow piece of the paper's splines may sweep several).
constexpr double kSampleAngle = 0.02;  // [rad] of joint motion between samples
constexpr int kMaxPieceSamples = 1 << 16;
int samples_of_piece(const Motion& m, std::size_t i, double t0, double t1) {
  const double turn = m.piece_speed_bound(i) * (t1 - t0);  // [rad], at most
  const double n = std::ceil(turn / kSampleAngle);
  return static_cast<int>(std::clamp(n, double{kPieceSamples}, double{kMaxPieceSamples}));
}

// A sampled local peak of |f_j| on one piece, between its neighbouring samples,
// and how high the true peak there can reach: the sample plus its second
// difference, eight times what a parabola through the three samples would add.
// At an end of the piece the peak may lie between the end and its neighbour,
// where no sample sees it: there the bound is twice the first and second
// differences of the three samples at that end (a bump between the first two
// samples bends the third far down).
struct PeakCandidate {
  std::size_t piece;
  int joint;
  double lo, hi, reach;
};

template <class F>
Vec2 continuous_max(const Motion& m, F f) {
  const auto breaks = m.breaks();
  Vec2 peak = Vec2::Zero();
  JointState s;
  const std::size_t pieces = m.piece_count();
  std::vector<Vec2> v;
  std::vector<double> tq;
  std::vector<PeakCandidate> candidates;
  for (std::size_t i = 0; i < pieces; ++i) {
    const double t0 = breaks[i], t1 = breaks[i + 1];
    const int n = samples_of_piece(m, i, t0, t1);
    v.resize(static_cast<std::size_t>(n) + 1);
    tq.resize(static_cast<std::size_t>(n) + 1);
    for (int q = 0; q <= n; ++q) {
      const auto k = static_cast<std::size_t>(q);
      tq[k] = t0 + (t1 - t0) * static_cast<double>(q) / n;
      m.on_piece(i, tq[k], s);
      v[k] = f(s, tq[k]).cwiseAbs();
      peak = peak.cwiseMax(v[k]);
    }
    // Every sampled local peak, the piece's ends included (a peak just inside
    // a piece next to its end shows only as a larger end sample).
    const auto last = static_cast<std::size_t>(n);
    for (int j = 0; j < 2; ++j)
      for (std::size_t k = 0; k <= last; ++k) {
        const auto at = [&](std::size_t q) { return v[q][j]; };
        if (!detail::is_sampled_peak(at, k, last + 1)) continue;
        const double b = v[k][j];
        const double before = k > 0 ? v[k - 1][j] : -1.0, after = k < last ? v[k + 1][j] : -1.0;
        double rise = 2.0 * b - before - after;
        if (k == 0) rise = 2.0 * (std::abs(b - v[1][j]) + std::abs(b - 2.0 * v[1][j] + v[2][j]));
        if (k == last)
          rise = 2.0 * (std::abs(b - v[last - 1][j]) +
                        std::abs(b - 2.0 * v[last - 1][j] + v[last - 2][j]));
        // One that cannot rise above the largest sample so far cannot raise the
        // maximum (which is at least that): not kept.
        if (b + rise <= peak[j]) continue;
        candidates.push_back({i, j, tq[k > 0 ? k - 1 : 0], tq[std::min(k + 1, last)], b + rise});
      }
  }
  // Only a peak that can rise above the largest sample can raise the maximum:
  // the others are not searched (most pieces' peaks lie far below it, and a
  // component that is zero throughout, such as the tip speed's second, has a
  // "peak" at every sample).
  for (const PeakCandidate& c : candidates) {
    if (c.reach <= peak[c.joint]) continue;
    const auto g = [&](double t) {
      m.on_piece(c.piece, t, s);
      return std::abs(f(s, t)[c.joint]);
    };
    peak[c.joint] = std::max(peak[c.joint], detail::bracket_max(g, c.lo, c.hi));
  }
  return peak * (1.0 + kPeakMargin);
}

}  // namespace

bool LimitChecks::holds(LimitKind kind) const {
  const double bound = 1.0 + tolerance;
  const auto within = [bound](const Vec2& ratio) { return (ratio.array() <= bound).all(); };
  switch (kind) {
    case LimitKind::velocity: return within(velocity_ratio);
    case LimitKind::acceleration: return within(acceleration_ratio);
    case LimitKind::torque: return !torque_ratio || within(*torque_ratio);
    case LimitKind::jerk: return !jerk_ratio || within(*jerk_ratio);
    case LimitKind::speed_limit: return !tip_speed_ratio || *tip_speed_ratio <= bound;
    case LimitKind::position:          // a path beyond them is an input error, never a plan
    case LimitKind::moving_obstacles:  // a motion that meets one is infeasible, never a plan
    case LimitKind::speed_profile: return true;
  }
  return true;
}

bool LimitChecks::all_hold() const {
  return std::all_of(kLimitKinds.begin(), kLimitKinds.end(),
                     [this](LimitKind kind) { return holds(kind); });
}

JointState Result::state(double t) const {
  if (std::isnan(t)) throw InputError("state(t): t must be a time in seconds, got nan");
  JointState s;
  at_time(t, s);
  return s;
}

std::size_t Result::move_at(double t) const {
  std::size_t k = 0;
  while (k + 1 < moves.size() && t >= moves[k + 1].t_start) ++k;
  return k;
}

const ArmParams& Result::arm_at(double t) const {
  return moves.empty() ? problem.arm : moves[move_at(t)].arm;
}

Vec2 Result::torque(double t) const {
  const JointState s = state(t);
  return inverse_dynamics(arm_at(t), s.phi, s.dphi, s.ddphi);
}

Vec2 Result::tip(double t) const { return forward_kinematics(problem.arm, state(t).phi); }

double Result::tip_speed(double t) const {
  const JointState s = state(t);
  return tip_velocity(problem.arm, s.phi, s.dphi).norm();
}

std::optional<double> Result::profile_speed(double t) const {
  if (!problem.profile || !has_motion()) return std::nullopt;
  return method_entry(method).profile_speed(*this, std::clamp(t, 0.0, duration));
}

std::optional<double> Result::max_chord_deviation() const {
  if (problem.geometry || !has_motion() || problem.knots.size() < 2) return std::nullopt;
  return detail::max_chord_deviation(*this);
}

Vec2 Result::max_torque() const {
  if (maxima.torque) return *maxima.torque;
  Vec2 worst = Vec2::Zero();
  for (const double payload : payloads_to_check(problem))
    worst = worst.cwiseMax(max_torque_at(payload));
  return worst;
}

Vec2 Result::max_torque_at(double payload) const {
  if (!has_motion()) return Vec2::Zero();
  // `payload` wherever the payload is not a move's own (a program's move with a
  // `payload` keeps it).
  const auto torque = [this, payload](const JointState& s, double t) {
    ArmParams arm = arm_at(t);
    if (moves.empty() || moves[move_at(t)].payload_range) arm.mb = payload;
    return inverse_dynamics(arm, s.phi, s.dphi, s.ddphi);
  };
  // Before the start and after the end the arm holds still: gravity alone.
  const Vec2 at_rest = torque(state(-1.0), -1.0)
                           .cwiseAbs()
                           .cwiseMax(torque(state(duration + 1.0), duration + 1.0).cwiseAbs());
  // Torque is not polynomial on a piece: a peak narrower than the sampling can
  // rise a little above the refined samples, so its bound is widened more.
  constexpr double kTorqueMargin = 1e-5;  // relative
  return (continuous_max(motion, torque) * (1.0 + kTorqueMargin)).cwiseMax(at_rest);
}

double Result::max_tip_speed() const {
  if (!has_motion()) return 0.0;
  const auto speed = [this](const JointState& s, double) {
    return Vec2(tip_velocity(problem.arm, s.phi, s.dphi).norm(), 0.0);
  };
  return continuous_max(motion, speed)[0];
}

Vec2 Result::max_jerk() const {
  if (maxima.jerk) return *maxima.jerk;
  if (!has_motion()) return Vec2::Zero();
  return continuous_max(motion, [](const JointState& s, double) { return s.dddphi; });
}

void finish_plan(Result& result, double tolerance) {
  if (result.has_motion()) {
    const Motion& m = result.motion;
    result.maxima.velocity = continuous_max(m, [](const JointState& s, double) { return s.dphi; });
    result.maxima.acceleration =
        continuous_max(m, [](const JointState& s, double) { return s.ddphi; });
  }
  detail::finish_limit_checks(result, tolerance);
}

std::vector<double> sample_times(double duration, double rate) {
  detail::require_positive("output.rate", rate);
  detail::require_positive("duration", duration);
  // A mistyped rate must not ask for billions of samples.
  constexpr double kMaxSamples = 1e7;
  if (duration * rate > kMaxSamples)
    throw InputError("output.rate " + detail::num(rate) + " Hz over a duration of " +
                     detail::num(duration) + " s gives " + detail::num(duration * rate) +
                     " samples, more than " + detail::num(kMaxSamples));
  // A sample closer to the end than this is the end itself (rate * duration may be whole).
  constexpr double kSameTime = 1e-9;  // [s]
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(duration * rate) + 2);
  for (std::size_t k = 0;; ++k) {
    const double tk = static_cast<double>(k) / rate;
    if (tk >= duration - kSameTime) break;
    t.push_back(tk);
  }
  t.push_back(duration);
  return t;
}

std::vector<Sample> sample(const Result& result, double rate) {
  const auto& arm = result.problem.arm;
  const auto times = sample_times(result.duration, rate);
  std::vector<Sample> samples;
  samples.reserve(times.size());
  const MethodEntry* entry = result.problem.profile ? &method_entry(result.method) : nullptr;
  JointState s;
  // With obstacles, the least distance to them at each sample.
  const Cell* cell = result.problem.cell && !result.problem.cell->obstacles.empty()
                         ? &*result.problem.cell
                         : nullptr;
  for (double t : times) {
    result.at_time(t, s);
    Sample q{};
    q.t = t;
    q.phi = s.phi;
    q.dphi = s.dphi;
    q.ddphi = s.ddphi;
    q.dddphi = s.dddphi;
    q.tip = forward_kinematics(arm, s.phi);
    q.speed = tip_velocity(arm, s.phi, s.dphi).norm();
    if (entry) q.profile_speed = entry->profile_speed(result, t);
    q.tau = inverse_dynamics(result.arm_at(t), s.phi, s.dphi, s.ddphi);
    q.move = result.move_at(t);
    if (cell) q.clearance = clearance(arm, *cell, s.phi, t).distance;
    samples.push_back(q);
  }
  return samples;
}

}  // namespace twolink
