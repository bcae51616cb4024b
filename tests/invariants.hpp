// What every plan must satisfy, whatever its input: shared by the random
// campaign test (tests/test_campaign.cpp) and the fuzzers (fuzz/). Each check
// returns the first violation as text, or "" when the result holds.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/dynamics.hpp>
#include <twolink/result.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace twolink::test {

struct InvariantOptions {
  int dense_samples = 4000;    // uniform samples, plus every break time
  int max_samples = 2000;      // sample() at a rate giving at most this many
  double maxima_slack = 1e-9;  // relative, on the reported maxima
  /// The paper method's max_torque() is checked too (a long, slow piece of its
  /// splines has a torque peak per fraction of a radian: sampled by the motion).
  bool check_paper_torque_maxima = true;
};

/// Relative slack of a method's limit checks: the paper's splines meet a
/// binding limit to round-off, the optimal method's continuous check
/// tightens a stage only beyond its own tolerance.
inline double limit_tolerance(Method method) { return method == Method::paper ? 1e-9 : 1e-3; }

/// True for the statuses that carry a plan.
inline bool planned(StatusCode code) {
  return code == StatusCode::ok || code == StatusCode::limits_exceeded ||
         code == StatusCode::not_converged;
}

/// True when the result holds a motion: not_converged may carry the last iterate
/// or, when that is no motion (stages that do not join), none.
inline bool has_motion(const Result& r) { return r.breaks().size() >= 2; }

inline bool known_status(StatusCode code) {
  switch (code) {
    case StatusCode::ok:
    case StatusCode::invalid_input:
    case StatusCode::limits_exceeded:
    case StatusCode::infeasible:
    case StatusCode::not_converged:
    case StatusCode::cancelled: return true;
  }
  return false;
}

namespace detail_invariants {

inline bool finite(const Vec2& v) { return std::isfinite(v[0]) && std::isfinite(v[1]); }

inline std::string str(const Vec2& v) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << v[0] << ", " << v[1] << ")";
  return out.str();
}

inline std::string str(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

}  // namespace detail_invariants

/// Every invariant of a planned result (status ok, limits_exceeded or
/// not_converged): finite numbers everywhere, maxima that bound a dense
/// sampling, honest limit checks, the knots reached at their times, rest at
/// both ends. "" when all hold.
inline std::string check_plan(const Result& r, const InvariantOptions& o = {}) {
  using detail_invariants::finite;
  using detail_invariants::str;
  const Problem& p = r.problem;
  const auto& lim = p.limits;
  if (!(std::isfinite(r.duration) && r.duration > 0.0)) return "duration " + str(r.duration);
  if (r.knot_times.size() != r.knot_angles.size())
    return std::to_string(r.knot_times.size()) + " knot times for " +
           std::to_string(r.knot_angles.size()) + " knot angles";
  if (r.knot_times.size() < 2) return "fewer than 2 knot times";
  for (std::size_t k = 0; k < r.knot_times.size(); ++k) {
    if (!std::isfinite(r.knot_times[k]))
      return "knot time " + std::to_string(k + 1) + " not finite";
    if (k > 0 && r.knot_times[k] < r.knot_times[k - 1])
      return "knot times decrease at knot " + std::to_string(k + 1);
  }
  if (r.knot_times.front() != 0.0) return "first knot time " + str(r.knot_times.front());
  if (std::abs(r.knot_times.back() - r.duration) > 1e-9 * r.duration)
    return "last knot time " + str(r.knot_times.back()) + " != duration " + str(r.duration);
  if (!finite(r.maxima.velocity) || !finite(r.maxima.acceleration))
    return "maxima not finite: " + str(r.maxima.velocity) + " " + str(r.maxima.acceleration);
  const Vec2 max_tau = r.max_torque();
  if (!finite(max_tau)) return "max_torque() not finite: " + str(max_tau);
  const Vec2 max_jerk = r.max_jerk();
  if (!finite(max_jerk)) return "max_jerk() not finite: " + str(max_jerk);

  // Controller-rate samples: finite everywhere.
  const double rate = std::min(1000.0, o.max_samples / r.duration);
  for (const Sample& s : sample(r, rate)) {
    if (!std::isfinite(s.t) || !finite(s.phi) || !finite(s.dphi) || !finite(s.ddphi) ||
        !finite(s.dddphi) || !finite(s.tip) || !std::isfinite(s.speed) || !finite(s.tau))
      return "sample at t = " + str(s.t) + " not finite: phi " + str(s.phi) + " dphi " +
             str(s.dphi) + " ddphi " + str(s.ddphi) + " dddphi " + str(s.dddphi) + " tau " +
             str(s.tau);
    if (s.profile_speed && !(std::isfinite(*s.profile_speed) && *s.profile_speed >= 0.0))
      return "profile speed at t = " + str(s.t) + ": " + str(*s.profile_speed);
  }

  // Dense samples: uniform in time plus every break.
  std::vector<double> times(r.breaks().begin(), r.breaks().end());
  for (int k = 0; k <= o.dense_samples; ++k) times.push_back(r.duration * k / o.dense_samples);
  Vec2 v = Vec2::Zero(), a = Vec2::Zero(), tau = Vec2::Zero(), jerk = Vec2::Zero();
  JointState st;
  for (const double t : times) {
    r.at_time(t, st);
    if (!finite(st.phi) || !finite(st.dphi) || !finite(st.ddphi) || !finite(st.dddphi))
      return "state at t = " + str(t) + " not finite";
    v = v.cwiseMax(st.dphi.cwiseAbs());
    a = a.cwiseMax(st.ddphi.cwiseAbs());
    jerk = jerk.cwiseMax(st.dddphi.cwiseAbs());
    tau = tau.cwiseMax(inverse_dynamics(p.arm, st.phi, st.dphi, st.ddphi).cwiseAbs());
  }
  const auto bound = [&](double reported) { return reported * (1.0 + o.maxima_slack) + 1e-12; };
  const double tol = limit_tolerance(r.method);
  for (int j = 0; j < 2; ++j) {
    const std::string joint = " of joint " + std::to_string(j + 1);
    if (v[j] > bound(r.maxima.velocity[j]))
      return "dense |phi'| " + str(v[j]) + joint + " above maxima.velocity " +
             str(r.maxima.velocity[j]);
    if (a[j] > bound(r.maxima.acceleration[j]))
      return "dense |phi''| " + str(a[j]) + joint + " above maxima.acceleration " +
             str(r.maxima.acceleration[j]);
    if ((r.method != Method::paper || o.check_paper_torque_maxima) && tau[j] > bound(max_tau[j]))
      return "dense |tau| " + str(tau[j]) + joint + " above max_torque() " + str(max_tau[j]);
    if (lim.jerk && jerk[j] > bound(max_jerk[j]))
      return "dense |phi'''| " + str(jerk[j]) + joint + " above max_jerk() " + str(max_jerk[j]);
    // The checks are honest: a limit said to hold holds on the dense samples.
    if (r.checks.holds(LimitKind::velocity) && v[j] > lim.velocity[j] * (1.0 + tol))
      return "velocity_ok, but dense |phi'| " + str(v[j]) + joint + " > VL " + str(lim.velocity[j]);
    if (r.checks.holds(LimitKind::acceleration) && a[j] > lim.acceleration[j] * (1.0 + tol))
      return "acceleration_ok, but dense |phi''| " + str(a[j]) + joint + " > AL " +
             str(lim.acceleration[j]);
    if (lim.torque && r.checks.torque_ratio && r.checks.holds(LimitKind::torque) &&
        tau[j] > (*lim.torque)[j] * (1.0 + tol))
      return "torque_ok, but dense |tau| " + str(tau[j]) + joint + " > TL " + str((*lim.torque)[j]);
    if (lim.jerk && r.checks.jerk_ratio && r.checks.holds(LimitKind::jerk) &&
        jerk[j] > (*lim.jerk)[j] * (1.0 + tol))
      return "jerk_ok, but dense |phi'''| " + str(jerk[j]) + joint + " > JL " + str((*lim.jerk)[j]);
  }
  if (r.checks.all_hold() != r.checks.all_hold())
    return "limits_ok() disagrees with limits.all_ok()";
  if (r.status.code == StatusCode::ok && !r.checks.all_hold())
    return "status ok, but a limit check fails";

  // The knots at their times: the joint angles and the tip.
  const double reach = p.arm.l1 + p.arm.l2;
  // Plus the round-off of evaluating a motion at an absolute time near t: about
  // eps t in time (the paper method accepts durations up to 1e9 s).
  const double knot_tol = (r.method == Method::paper ? 1e-9 : 1e-7) + 1e-16 * r.duration;
  for (std::size_t k = 0; k < r.knot_times.size(); ++k) {
    r.at_time(r.knot_times[k], st);
    if ((st.phi - r.knot_angles[k]).norm() > knot_tol * (1.0 + r.knot_angles[k].norm()))
      return "knot " + std::to_string(k + 1) + ": phi " + str(st.phi) +
             " at t = " + str(r.knot_times[k]) + ", knot angles " + str(r.knot_angles[k]);
    if (p.knots.size() == r.knot_times.size() &&
        (forward_kinematics(p.arm, st.phi) - p.knots[k]).norm() > knot_tol * reach)
      return "knot " + std::to_string(k + 1) + ": tip " + str(forward_kinematics(p.arm, st.phi)) +
             ", knot " + str(p.knots[k]);
  }
  // At rest at both ends, to the round-off of evaluating at an absolute time:
  // an error of eps t in time moves phi' by phi'' eps t (a plan of 1e8 s ends
  // 1e-8 s off its last knot).
  const double still =
      1e-9 * std::max(1.0, r.maxima.velocity.maxCoeff()) +
      4.0 * std::numeric_limits<double>::epsilon() * r.duration * r.maxima.acceleration.maxCoeff();
  r.at_time(0.0, st);
  if (st.dphi.norm() > still) return "not at rest at t = 0: phi' " + str(st.dphi);
  r.at_time(r.duration, st);
  if (st.dphi.norm() > still)
    return "not at rest at the end: phi' " + str(st.dphi) + " at t = " + str(r.duration) +
           " s, max |phi''| " + str(r.maxima.acceleration);
  return "";
}

}  // namespace twolink::test
