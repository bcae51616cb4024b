#include "optimal/continuous_check.hpp"

#include <twolink/optimal.hpp>

#include "multiversion.hpp"
#include "peak_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace twolink::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Tightening aims this far inside the limit, so one round normally suffices.
constexpr double kTightenMargin = 1e-5;
// Points per stage, less one, at which torque and tip speed are checked.
constexpr int kStageChecks = 8;
// The search for an excess between samples stops when its place is known to
// 2^-19 of two sample intervals: the interpolated speeds are no finer than that.
constexpr int kExcessBits = 20;
// A row within this fraction of its range from a bound counts as holding with equality.
constexpr double kActiveRow = 1e-6;

// tau_j over a stage whose A, B and g are the quadratics through their values
// at its ends and middle (p0, pm, p1) and x = x0 + X r, r in [0, 1]: a cubic in
// r, its coefficients t0 + t1 r + t2 r^2 + t3 r^3. With the tip payload dm [kg]
// more than arm.mb (the torque is affine in it: PathPoint::Ap, Bp, gp).
std::array<double, 4> stage_torque(const PathPoint& p0, const PathPoint& pm, const PathPoint& p1,
                                   int j, double u, double x0, double X, double dm) {
  // A quadratic's coefficients q0 + q1 r + q2 r^2 from its values at 0, 1/2, 1.
  const auto quadratic = [](double v0, double vm, double v1) {
    return std::array<double, 3>{v0, -3.0 * v0 + 4.0 * vm - v1, 2.0 * v0 - 4.0 * vm + 2.0 * v1};
  };
  const auto shifted = [dm, j](const Vec2& v, const Vec2& per_kg) { return v[j] + dm * per_kg[j]; };
  const auto a = quadratic(shifted(p0.A, p0.Ap), shifted(pm.A, pm.Ap), shifted(p1.A, p1.Ap));
  const auto b = quadratic(shifted(p0.B, p0.Bp), shifted(pm.B, pm.Bp), shifted(p1.B, p1.Bp));
  const auto g = quadratic(shifted(p0.g, p0.gp), shifted(pm.g, pm.gp), shifted(p1.g, p1.gp));
  return {a[0] * u + b[0] * x0 + g[0], a[1] * u + b[1] * x0 + b[0] * X + g[1],
          a[2] * u + b[2] * x0 + b[1] * X + g[2], b[2] * X};
}

double cubic_abs(const std::array<double, 4>& t, double r) {
  return std::abs(((t[3] * r + t[2]) * r + t[1]) * r + t[0]);
}

// max |t0 + t1 r + t2 r^2 + t3 r^3| on [0, 1]: at an end or a root of its slope.
double cubic_peak(const std::array<double, 4>& t) {
  const auto tau = [&](double r) { return cubic_abs(t, r); };
  double peak = std::max(tau(0.0), tau(1.0));
  // Roots of t1 + 2 t2 r + 3 t3 r^2, in the form free of cancellation.
  const double qa = 3.0 * t[3], qb = 2.0 * t[2], qc = t[1];
  const auto take = [&](double r) {
    if (r > 0.0 && r < 1.0) peak = std::max(peak, tau(r));
  };
  if (qa == 0.0) {
    if (qb != 0.0) take(-qc / qb);
    return peak;
  }
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0) return peak;
  const double h = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
  if (h != 0.0) take(qc / h);
  take(h / qa);
  return peak;
}

}  // namespace

TWOLINK_HOT_PATH StageCheck check_stage(const StageConstraints& stages, const OptimalWorkspace& ws,
                                        std::size_t i) {
  const auto& lim = stages.problem().limits;
  const PathPoint& p0 = stages.grid(i);
  const PathPoint& p1 = stages.grid(i + 1);
  const double d = stages.step(i), x0 = ws.x[i], u = ws.u[i];
  StageCheck c;
  // sdot at the stage's ends, for both joints.
  const double sdot0 = std::sqrt(std::max(0.0, x0)),
               sdot1 = std::sqrt(std::max(0.0, x0 + 2.0 * u * d));
  for (int j = 0; j < 2; ++j) {
    // On the stage (r = s - s_i): phi_s = d1 + d2 r + 3 c3 r^2, phi_ss = d2 + 6 c3 r,
    // x = x0 + 2 u r, so phi'' = phi_s u + phi_ss x = e0 + e1 r + e2 r^2 exactly.
    const double c3 = ws.c3[2 * i + static_cast<std::size_t>(j)];
    const double e0 = u * p0.d1[j] + p0.d2[j] * x0;
    const double e1 = 3.0 * u * p0.d2[j] + 6.0 * c3 * x0;
    const double e2 = 15.0 * u * c3;
    const auto acc = [&](double r) { return (e2 * r + e1) * r + e0; };
    const auto vel = [&](double r) {
      const double ds = (3.0 * c3 * r + p0.d2[j]) * r + p0.d1[j];
      return std::abs(ds * std::sqrt(std::max(0.0, x0 + 2.0 * u * r)));
    };
    double a_max = std::max(std::abs(e0), std::abs(acc(d)));
    const double ds1 = (3.0 * c3 * d + p0.d2[j]) * d + p0.d1[j];
    double v_max = std::max(std::abs(p0.d1[j]) * sdot0, std::abs(ds1) * sdot1);
    const auto inside = [d](double r) { return r > 0.0 && r < d; };
    if (e2 != 0.0) {
      const double vertex = -e1 / (2.0 * e2);
      if (inside(vertex)) a_max = std::max(a_max, std::abs(acc(vertex)));
    }
    // phi' is extreme where phi'' = 0, since d phi'/ds = phi'' / sdot: the
    // roots of e2 r^2 + e1 r + e0, in the form free of cancellation.
    const double disc = e1 * e1 - 4.0 * e2 * e0;
    if (disc >= 0.0) {
      const double h = -0.5 * (e1 + std::copysign(std::sqrt(disc), e1));
      if (h != 0.0 && inside(e0 / h)) v_max = std::max(v_max, vel(e0 / h));
      if (e2 != 0.0 && inside(h / e2)) v_max = std::max(v_max, vel(h / e2));
    }
    // Torque, not polynomial in s: A, B and g from the quadratics through
    // their values at the stage's ends and middle, at kStageChecks + 1 points.
    // Without torque limits nothing reads it.
    double t_max = 0.0;
    if (lim.torque) {
      // At every payload the rows bound: arm.mb, or both ends of a range.
      c.torque[j] = 0.0;
      for (std::size_t e = 0; e < stages.payload_ends(); ++e) {
        const auto t =
            stage_torque(p0, ws.mid_points[i], p1, j, u, x0, 2.0 * u * d, stages.payload_shift(e));
        double sampled = 0.0;
        for (int q = 0; q <= kStageChecks; ++q)
          sampled = std::max(sampled, cubic_abs(t, static_cast<double>(q) / kStageChecks));
        t_max = std::max(t_max, sampled);
        // The reported maximum: the cubic's exact peak on the stage (the samples
        // decide the tightening, as they always have).
        c.torque[j] = std::max({c.torque[j], sampled, cubic_peak(t)});
      }
    }
    c.velocity[j] = v_max;
    c.acceleration[j] = a_max;
    c.velocity_ratio = std::max(c.velocity_ratio, v_max / lim.velocity[j]);
    c.acceleration_ratio = std::max(c.acceleration_ratio, a_max / lim.acceleration[j]);
    if (lim.torque) c.torque_ratio = std::max(c.torque_ratio, t_max / (*lim.torque)[j]);
  }
  const auto& profile = stages.profile();
  const auto cap = stages.speed_cap();
  if (profile || cap) {
    // Tip speed against the profile at kStageChecks + 1 points of the stage,
    // with w (and its integral, the arc length) from the quadratic through w
    // at the stage's ends and middle: no further kinematics needed. Where the
    // speed ramps up from rest the ratio of speed to bound varies to first
    // order in the stage length, so the ends and middle alone miss it.
    // On a stage that starts or ends at rest, speed and bound both grow as
    // sqrt(r) from that end, and the excess can peak between the first two
    // samples while both lie on the bound: there every sampled local peak is
    // searched between its neighbours. Elsewhere both are smooth and the
    // samples are dense enough.
    const double w0 = p0.w, wm = ws.mid_w[i], w1 = p1.w;
    const auto speed_and_bound = [&](double r) {
      const double r2 = r * r, r3 = r2 * r;
      const double w =
          w0 * (2.0 * r2 - 3.0 * r + 1.0) + wm * 4.0 * r * (1.0 - r) + w1 * r * (2.0 * r - 1.0);
      const double sigma =
          ws.sigma[i] + d * (w0 * (2.0 * r3 / 3.0 - 1.5 * r2 + r) +
                             wm * (2.0 * r2 - 4.0 * r3 / 3.0) + w1 * (2.0 * r3 / 3.0 - 0.5 * r2));
      const double speed = w * std::sqrt(std::max(0.0, x0 + 2.0 * u * d * r));
      // The profile and the cap bound the tip speed alike (the tightening below
      // treats an excess over either the same way).
      const double bound =
          std::min(profile ? std::sqrt((*profile)(sigma)) : kInf, cap ? *cap : kInf);
      return std::pair{speed, bound};
    };
    const auto excess = [&](double r) {
      const auto [speed, bound] = speed_and_bound(r);
      return speed - bound;
    };
    const auto take = [&](double speed, double bound) {
      if (speed - bound > c.profile_excess) {
        c.profile_excess = speed - bound;
        c.profile_ratio = bound > 0.0 ? speed / bound : kInf;
      }
    };
    std::array<double, kStageChecks + 1> e{};
    for (int q = 0; q <= kStageChecks; ++q) {
      const auto [speed, bound] = speed_and_bound(static_cast<double>(q) / kStageChecks);
      e[static_cast<std::size_t>(q)] = speed - bound;
      take(speed, bound);
    }
    const bool from_or_to_rest = x0 <= 0.0 || ws.x[i + 1] <= 0.0;
    for (int q = 0; from_or_to_rest && q <= kStageChecks; ++q) {
      const auto at = [&](std::size_t k) { return e[k]; };
      if (!is_sampled_peak(at, static_cast<std::size_t>(q), e.size())) continue;
      const double lo = static_cast<double>(std::max(q - 1, 0)) / kStageChecks;
      const double hi = static_cast<double>(std::min(q + 1, kStageChecks)) / kStageChecks;
      const auto [speed, bound] = speed_and_bound(bracket_peak(excess, lo, hi, kExcessBits).at);
      take(speed, bound);
    }
  }
  return c;
}

double check(const StageConstraints& stages, OptimalWorkspace& ws) {
  if (stages.problem().limits.torque) stages.need_mid_points();
  double worst = 0.0;
  for (std::size_t i = 0; i < stages.stages(); ++i) {
    ws.checks[i] = check_stage(stages, ws, i);
    worst = std::max(worst, ws.checks[i].worst());
  }
  return worst;
}

bool tighten(std::size_t stage_count, OptimalWorkspace& ws) {
  bool any = false;
  const auto over = [](double ratio) { return ratio > 1.0 + kOptimalRefineThreshold; };
  for (std::size_t i = 0; i < stage_count; ++i) {
    const auto& c = ws.checks[i];
    if (over(c.acceleration_ratio))
      ws.tight_acceleration[i] /= c.acceleration_ratio * (1.0 + kTightenMargin);
    if (over(c.torque_ratio)) ws.tight_torque[i] /= c.torque_ratio * (1.0 + kTightenMargin);
    const bool fast = c.profile_excess > kProfileRefineExcess;
    if (!over(c.worst()) && !fast) continue;  // most stages: nothing to tighten
    const double speed = std::max(c.velocity_ratio, fast ? c.profile_ratio : 0.0);
    // Scaling x at both ends of a stage by f scales x (linear) and u on it by
    // f, so speeds by sqrt(f) and accelerations by f: this also helps where
    // the excess is inside the stage and no limit binds at its ends.
    const auto inverse = [](double ratio) {
      return ratio > 0.0 ? 1.0 / ratio : 1.0;
    };  // 0 binds nothing
    const double f = std::min({1.0, inverse(speed * speed), inverse(c.acceleration_ratio),
                               inverse(c.torque_ratio)}) /
                     (1.0 + kTightenMargin);
    ws.tight_cap[i] = std::min(ws.tight_cap[i], f * ws.x[i]);
    ws.tight_cap[i + 1] = std::min(ws.tight_cap[i + 1], f * ws.x[i + 1]);
    any = true;
  }
  return any;
}

bool acceleration_bound(const StageConstraints& stages, const OptimalWorkspace& ws, std::size_t i) {
  const int count = stages.line_count();  // the rows without the target
  const std::size_t at = i * static_cast<std::size_t>(count);
  const double u = ws.u[i], x = ws.x[i];
  // From the lines the last backward pass kept: a u + b x within kActiveRow of
  // the row's range from hi or lo is u within kActiveRow (pu - pl) of pu + q x
  // or pl + q x. A pure row's line bounds nothing: such a stage reads its rows.
  bool pure_row = false;
  for (int r = 0; r < count; ++r) {
    const double q = ws.line_q[at + static_cast<std::size_t>(r)];
    const double pl = ws.line_pl[at + static_cast<std::size_t>(r)];
    const double pu = ws.line_pu[at + static_cast<std::size_t>(r)];
    if (!std::isfinite(pu)) {
      pure_row = true;
      continue;
    }
    const double tol = kActiveRow * (pu - pl);
    if (u >= pu + q * x - tol || u <= pl + q * x + tol) return true;
  }
  if (!pure_row) return false;
  Rows rows{};
  stages.stage_rows(i, rows);
  for (int r = 0; r < count; ++r) {
    const Row& row = rows[static_cast<std::size_t>(r)];
    if (!pure(row, stages.step(i))) continue;
    const double value = row.a * u + row.b * x;
    const double tol = kActiveRow * (row.hi - row.lo);
    if (value >= row.hi - tol || value <= row.lo + tol) return true;
  }
  return false;
}

}  // namespace twolink::detail
