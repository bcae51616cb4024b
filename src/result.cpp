#include <twolink/arm.hpp>
#include <twolink/dynamics.hpp>
#include <twolink/result.hpp>

#include "check.hpp"
#include "peak_search.hpp"

#include <algorithm>
#include <cmath>

namespace twolink {

namespace {

// Position and derivatives of one cubic piece c0 u^3 + c1 u^2 + c2 u + c3 at u.
struct Cubic {
  double p, d1, d2, d3;
};
Cubic cubic_at(const std::array<double, 4>& c, double u) {
  return {((c[0] * u + c[1]) * u + c[2]) * u + c[3], (3.0 * c[0] * u + 2.0 * c[1]) * u + c[2],
          6.0 * c[0] * u + 2.0 * c[1], 6.0 * c[0]};
}

// The state on piece `piece` of the paper's final splines at time t (the
// piece's own polynomial, also at and beyond its ends: one-sided values).
void paper_state(const JointTrajectory& traj, std::size_t piece, double t, State& out) {
  for (int j = 0; j < 2; ++j) {
    const CubicSpline& spline = traj.joint(j);
    const Cubic q = cubic_at(spline.coefficients()[piece], t - spline.x()[piece]);
    out.phi[j] = q.p;
    out.dphi[j] = q.d1;
    out.ddphi[j] = q.d2;
    out.dddphi[j] = q.d3;
  }
}

// The state on stage `stage` of the optimal time law at time t: s(t) is the
// stage's cubic in t, phi(s) the path piece holding the stage (knots are grid
// points, so a stage never crosses a knot).
void optimal_state(const OptimalDetails& d, std::size_t stage, double t, State& out) {
  const TimeLaw& law = d.law;
  const double tau = t - law.t[stage];
  const double j = law.sdddot[stage];
  const double a = law.sddot[stage] + j * tau;
  // Round-off must not take s out of its stage or make the speed negative.
  const double v = std::max(0.0, law.sdot[stage] + (law.sddot[stage] + 0.5 * j * tau) * tau);
  const double s = std::clamp(
      law.s[stage] + (law.sdot[stage] + (0.5 * law.sddot[stage] + j * tau / 6.0) * tau) * tau,
      law.s[stage], law.s[stage + 1]);
  const std::size_t piece = d.path[0].piece_of(0.5 * (law.s[stage] + law.s[stage + 1]));
  for (int k = 0; k < 2; ++k) {
    const CubicSpline& spline = d.path[static_cast<std::size_t>(k)];
    const Cubic q = cubic_at(spline.coefficients()[piece], s - spline.x()[piece]);
    out.phi[k] = q.p;
    out.dphi[k] = q.d1 * v;
    out.ddphi[k] = q.d1 * a + q.d2 * v * v;
    out.dddphi[k] = q.d1 * j + 3.0 * q.d2 * v * a + q.d3 * v * v * v;
  }
}

std::size_t piece_count(const Result& r) {
  if (const auto* p = r.paper()) return p->final.joint(0).piece_count();
  return r.optimal()->law.sdddot.size();
}

// Piece holding time t in [0, duration] (the earlier one at a break).
std::size_t piece_at(std::span<const double> breaks, double t) {
  const auto it = std::upper_bound(breaks.begin() + 1, breaks.end() - 1, t);
  return static_cast<std::size_t>(it - (breaks.begin() + 1));
}

void state_on_piece(const Result& r, std::size_t piece, double t, State& out) {
  if (const auto* p = r.paper()) {
    paper_state(p->final, piece, p->final.knot_times().front() + t, out);
  } else {
    optimal_state(*r.optimal(), piece, t, out);
  }
}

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
// The largest |phi_j'| on piece i of the paper's splines (a quadratic's ends
// and vertex), else the motion's largest.
double piece_speed(const Result& r, std::size_t i) {
  const auto* p = r.paper();
  if (p == nullptr) return r.maxima.velocity.maxCoeff();
  double top = 0.0;
  for (int j = 0; j < 2; ++j) {
    const CubicSpline& spline = p->final.joint(j);
    const auto& c = spline.coefficients()[i];
    const double h = spline.x()[i + 1] - spline.x()[i];
    const auto d1 = [&](double u) { return (3.0 * c[0] * u + 2.0 * c[1]) * u + c[2]; };
    top = std::max({top, std::abs(d1(0.0)), std::abs(d1(h))});
    if (c[0] != 0.0) {
      const double vertex = -c[1] / (3.0 * c[0]);
      if (vertex > 0.0 && vertex < h) top = std::max(top, std::abs(d1(vertex)));
    }
  }
  return top;
}

int samples_of_piece(const Result& r, std::size_t i, double t0, double t1) {
  const double turn = piece_speed(r, i) * (t1 - t0);  // [rad], at most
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
Vec2 continuous_max(const Result& r, F f) {
  const auto breaks = r.breaks();
  Vec2 peak = Vec2::Zero();
  State s;
  const std::size_t pieces = piece_count(r);
  std::vector<Vec2> v;
  std::vector<double> tq;
  std::vector<PeakCandidate> candidates;
  for (std::size_t i = 0; i < pieces; ++i) {
    const double t0 = breaks[i], t1 = breaks[i + 1];
    const int n = samples_of_piece(r, i, t0, t1);
    v.resize(static_cast<std::size_t>(n) + 1);
    tq.resize(static_cast<std::size_t>(n) + 1);
    for (int q = 0; q <= n; ++q) {
      const auto k = static_cast<std::size_t>(q);
      tq[k] = t0 + (t1 - t0) * static_cast<double>(q) / n;
      state_on_piece(r, i, tq[k], s);
      v[k] = f(s, tq[k]).cwiseAbs();
      peak = peak.cwiseMax(v[k]);
    }
    // Every sampled local peak, the piece's ends included (a peak just inside
    // a piece next to its end shows only as a larger end sample).
    const auto last = static_cast<std::size_t>(n);
    for (int j = 0; j < 2; ++j)
      for (std::size_t k = 0; k <= last; ++k) {
        const double b = v[k][j];
        const double before = k > 0 ? v[k - 1][j] : -1.0, after = k < last ? v[k + 1][j] : -1.0;
        if (b < before || b < after) continue;
        double rise = 2.0 * b - before - after;
        if (k == 0) rise = 2.0 * (std::abs(b - v[1][j]) + std::abs(b - 2.0 * v[1][j] + v[2][j]));
        if (k == last)
          rise = 2.0 * (std::abs(b - v[last - 1][j]) +
                        std::abs(b - 2.0 * v[last - 1][j] + v[last - 2][j]));
        candidates.push_back({i, j, tq[k > 0 ? k - 1 : 0], tq[std::min(k + 1, last)], b + rise});
      }
  }
  // Only a peak that can reach the largest sample can raise the maximum: the
  // others are not searched (most pieces' peaks lie far below it).
  for (const PeakCandidate& c : candidates) {
    if (c.reach < peak[c.joint]) continue;
    const auto g = [&](double t) {
      state_on_piece(r, c.piece, t, s);
      return std::abs(f(s, t)[c.joint]);
    };
    peak[c.joint] = std::max(peak[c.joint], detail::bracket_max(g, c.lo, c.hi));
  }
  return peak * (1.0 + kPeakMargin);
}

}  // namespace

void Result::at_time(double t, State& out) const {
  const auto b = breaks();
  if (b.size() < 2) {  // nothing planned (infeasible)
    out = State{};
    return;
  }
  if (!(t >= 0.0) || t > duration) {  // at rest at an end (NaN: the start)
    const double end = t > duration ? duration : 0.0;
    state_on_piece(*this, t > duration ? b.size() - 2 : 0, end, out);
    out.dphi.setZero();
    out.ddphi.setZero();
    out.dddphi.setZero();
    return;
  }
  state_on_piece(*this, t >= duration ? b.size() - 2 : piece_at(b, t), t, out);
}

State Result::state(double t) const {
  // at_time answers NaN with the start state, never throwing; here that would be
  // a quietly wrong value.
  if (std::isnan(t)) throw InputError("state: the time t must be a number, got nan");
  State s;
  at_time(t, s);
  return s;
}

Vec2 Result::torque(double t) const {
  const State s = state(t);
  return inverse_dynamics(problem.arm, s.phi, s.dphi, s.ddphi);
}

Vec2 Result::tip(double t) const { return forward_kinematics(problem.arm, state(t).phi); }

double Result::tip_speed(double t) const {
  const State s = state(t);
  return tip_velocity(problem.arm, s.phi, s.dphi).norm();
}

std::optional<double> Result::profile_speed(double t) const {
  if (!problem.profile || breaks().size() < 2) return std::nullopt;
  if (const auto* p = paper()) {
    const auto& times = p->final.knot_times();
    return twolink::profile_speed(*problem.profile, times,
                                  times.front() + std::clamp(t, 0.0, duration));
  }
  const auto* o = optimal();
  return o->profile_bound(*problem.profile, o->law.at(t).s);
}

std::span<const double> Result::breaks() const {
  if (const auto* p = paper()) {
    if (p->final.joint(0).x().empty()) return {};
    return p->final.knot_times();
  }
  return optimal()->law.t;
}

Vec2 Result::max_torque() const {
  if (stored_max_torque) return *stored_max_torque;
  if (breaks().size() < 2) return Vec2::Zero();
  const auto torque = [this](const State& s, double) {
    return inverse_dynamics(problem.arm, s.phi, s.dphi, s.ddphi);
  };
  // Before the start and after the end the arm holds still: gravity alone.
  const Vec2 at_rest =
      torque(state(-1.0), 0.0).cwiseAbs().cwiseMax(torque(state(duration + 1.0), 0.0).cwiseAbs());
  // Torque is not polynomial on a piece: a peak narrower than the sampling can
  // rise a little above the refined samples, so its bound is widened more.
  constexpr double kTorqueMargin = 1e-5;  // relative
  return (continuous_max(*this, torque) * (1.0 + kTorqueMargin)).cwiseMax(at_rest);
}

double Result::max_tip_speed() const {
  if (breaks().size() < 2) return 0.0;
  const auto speed = [this](const State& s, double) {
    return Vec2(tip_velocity(problem.arm, s.phi, s.dphi).norm(), 0.0);
  };
  return continuous_max(*this, speed)[0];
}

Vec2 Result::max_jerk() const {
  if (stored_max_jerk) return *stored_max_jerk;
  if (breaks().size() < 2) return Vec2::Zero();
  if (const auto* p = paper()) {  // constant on each piece
    Vec2 peak = Vec2::Zero();
    for (int j = 0; j < 2; ++j)
      for (const auto& c : p->final.joint(j).coefficients())
        peak[j] = std::max(peak[j], std::abs(6.0 * c[0]));
    return peak;
  }
  return continuous_max(*this, [](const State& s, double) { return s.dddphi; });
}

double OptimalDetails::profile_bound(const SpeedProfile& profile, double s) const {
  // Tip arc length at s: cubic Hermite on the grid (d sigma / ds = path speed).
  const double sc = std::clamp(s, law.s.front(), law.s.back());
  const auto it = std::upper_bound(law.s.begin() + 1, law.s.end() - 1, sc);
  const auto i = static_cast<std::size_t>(it - (law.s.begin() + 1));
  const double h = law.s[i + 1] - law.s[i], r = (sc - law.s[i]) / h;
  const double h00 = (1.0 + 2.0 * r) * (1.0 - r) * (1.0 - r), h10 = r * (1.0 - r) * (1.0 - r);
  const double h01 = r * r * (3.0 - 2.0 * r), h11 = r * r * (r - 1.0);
  const double sigma = h00 * arc_length[i] + h10 * h * path_speed[i] + h01 * arc_length[i + 1] +
                       h11 * h * path_speed[i + 1];
  // The squared profile speed is linear in arc length between breakpoints.
  const auto& bp = profile.breakpoints;
  const auto sigma_of = [&](const ProfileBreakpoint& b) {
    return knot_arc_length[static_cast<std::size_t>(b.knot - 1)];
  };
  if (sigma <= sigma_of(bp.front())) return bp.front().speed;
  if (sigma >= sigma_of(bp.back())) return bp.back().speed;
  const auto k = std::upper_bound(bp.begin(), bp.end(), sigma,
                                  [&](double value, const auto& b) { return value < sigma_of(b); });
  const auto& b0 = *(k - 1);
  const double w = (sigma - sigma_of(b0)) / (sigma_of(*k) - sigma_of(b0));
  return std::sqrt((1.0 - w) * b0.speed * b0.speed + w * k->speed * k->speed);
}

TimeLaw::Point TimeLaw::at(double time) const {
  const double tc = std::clamp(time, 0.0, t.back());
  const auto it = std::upper_bound(t.begin() + 1, t.end() - 1, tc);
  const auto i = static_cast<std::size_t>(it - (t.begin() + 1));
  const double tau = tc - t[i], j = sdddot[i];
  const double a = sddot[i] + j * tau;
  const double v = sdot[i] + (sddot[i] + 0.5 * j * tau) * tau;
  const double pos = s[i] + (sdot[i] + (0.5 * sddot[i] + j * tau / 6.0) * tau) * tau;
  return {std::clamp(pos, s[i], s[i + 1]), std::max(0.0, v), a, j};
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
  State s;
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
    q.profile_speed = result.profile_speed(t);
    q.tau = inverse_dynamics(arm, s.phi, s.dphi, s.ddphi);
    samples.push_back(q);
  }
  return samples;
}

}  // namespace twolink
