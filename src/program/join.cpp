#include "program/joined.hpp"

#include "cell/clearance_check.hpp"
#include "check.hpp"
#include "limit_checks.hpp"
#include "position_limits.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

namespace twolink::detail {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The joined motion, built part by part.
struct MotionBuilder {
  std::array<std::vector<double>, 2> x;
  std::array<std::vector<std::array<double, 4>>, 2> c;
  TimeLaw law;

  bool empty() const { return law.t.empty(); }
  double s_end() const { return law.s.back(); }
  double t_end() const { return law.t.back(); }

  // The part's path pieces shifted by ds in s and by shift_j in phi_j, its law by
  // ds and dt; the part's first grid point is the builder's last.
  void append(const Motion& m, double ds, double dt, const Vec2& shift) {
    for (std::size_t j = 0; j < 2; ++j) {
      const CubicSpline& spline = m.path[j];
      for (std::size_t i = empty() ? 0 : 1; i < spline.x().size(); ++i)
        x[j].push_back(spline.x()[i] + ds);
      for (auto piece : spline.coefficients()) {
        piece[3] += shift[static_cast<Eigen::Index>(j)];
        c[j].push_back(piece);
      }
    }
    const TimeLaw& l = m.law;
    for (std::size_t i = empty() ? 0 : 1; i < l.t.size(); ++i) {
      law.s.push_back(l.s[i] + ds);
      law.t.push_back(l.t[i] + dt);
      law.sdot.push_back(l.sdot[i]);
    }
    law.sddot.insert(law.sddot.end(), l.sddot.begin(), l.sddot.end());
    law.sdddot.insert(law.sdddot.end(), l.sdddot.begin(), l.sdddot.end());
  }

  // A rest of `dwell` seconds where the motion stands: s stays, sdot = 0.
  void rest(double dwell) {
    law.s.push_back(s_end());
    law.t.push_back(t_end() + dwell);
    law.sdot.push_back(0.0);
    law.sddot.push_back(0.0);
    law.sdddot.push_back(0.0);
  }

  Motion motion() {
    Motion m;
    for (std::size_t j = 0; j < 2; ++j)
      m.path[j] = CubicSpline::from_pieces(std::move(x[j]), std::move(c[j]));
    m.law = std::move(law);
    return m;
  }
};

Vec2 first_angles(const Motion& m) { return {m.path[0].y().front(), m.path[1].y().front()}; }
Vec2 last_angles(const Motion& m) { return {m.path[0].y().back(), m.path[1].y().back()}; }

// The profiles end to end, breakpoints renumbered; the breakpoint a part starts
// with is the previous part's last (both rest at the shared knot).
std::optional<SpeedProfile> joined_profile(const std::vector<JoinPart>& parts) {
  SpeedProfile out;
  int knot_base = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Problem& p = parts[k].result.problem;
    if (!p.profile) return std::nullopt;
    for (std::size_t b = k == 0 ? 0 : 1; b < p.profile->breakpoints.size(); ++b) {
      ProfileBreakpoint bp = p.profile->breakpoints[b];
      bp.knot += knot_base;
      out.breakpoints.push_back(bp);
    }
    knot_base += static_cast<int>(p.knots.size()) - 1;
  }
  return out;
}

std::optional<KnotSpeedError> joined_speed_error(const std::vector<JoinPart>& parts) {
  KnotSpeedError out;
  double sum = 0.0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const auto& e = parts[k].result.knot_speed_error;
    if (!e) return std::nullopt;
    const std::size_t from = k == 0 ? 0 : 1;
    for (std::size_t i = from; i < e->speed.size(); ++i) {
      out.speed.push_back(e->speed[i]);
      out.profile_speed.push_back(e->profile_speed[i]);
      out.error.push_back(e->error[i]);
      sum += e->error[i] * e->error[i];
    }
  }
  out.error_norm = out.error.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(out.error.size()));
  return out;
}

// The maxima and checks of the whole; with speed caps that differ between the
// parts, each part's own check of its cap, the largest ratio reported.
void finish_joined(const std::vector<JoinPart>& parts, double tolerance, Result& out) {
  // The joined motion is the parts' motions one after the other (their angles
  // shifted by whole turns) and rests: its velocity and acceleration maxima are
  // the parts' own, which bound their continuous motions already.
  out.maxima.velocity = Vec2::Zero();
  out.maxima.acceleration = Vec2::Zero();
  for (const JoinPart& part : parts) {
    out.maxima.velocity = out.maxima.velocity.cwiseMax(part.result.maxima.velocity);
    out.maxima.acceleration = out.maxima.acceleration.cwiseMax(part.result.maxima.acceleration);
  }
  finish_limit_checks(out, tolerance);
  if (out.problem.speed_limit) return;
  std::optional<double> ratio;
  std::string exceeded;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const LimitChecks& c = parts[k].result.checks;
    if (!c.tip_speed_ratio) continue;
    ratio = std::max(ratio.value_or(0.0), *c.tip_speed_ratio);
    if (!c.holds(LimitKind::speed_limit))
      exceeded += std::string(exceeded.empty() ? "" : "; ") + "part " + std::to_string(k + 1) +
                  ": tip speed is " + num(100.0 * *c.tip_speed_ratio) + " % of its speed_limit " +
                  num(*parts[k].result.problem.speed_limit) + " m/s";
  }
  out.checks.tip_speed_ratio = ratio;
  if (exceeded.empty()) return;
  out.status = {StatusCode::limits_exceeded,
                out.status.ok() ? exceeded : out.status.message + "; " + exceeded};
}

}  // namespace

void join_parts(std::vector<JoinPart> parts, Problem whole, bool as_moves, Result& out) {
  if (parts.empty()) throw InputError("join: no parts to join");
  MotionBuilder builder;
  std::vector<Vec2> knots, knot_angles;
  std::vector<double> knot_times, t_start, sigma;
  std::optional<double> deviation;
  int refinements = 0;
  bool geometric = true;  // every part has a geometry: the whole's knots get arc lengths
  double sigma_base = 0.0;
  std::optional<double> cap = parts.front().result.problem.speed_limit;
  Vec2 end = Vec2::Zero();  // the joined path's last angles so far [rad]
  for (std::size_t k = 0; k < parts.size(); ++k) {
    Result& r = parts[k].result;
    if (!r.has_motion())
      throw InputError("join: part " + std::to_string(k + 1) + " has no motion to join");
    Vec2 shift = Vec2::Zero();
    double ds = -r.motion.path[0].x().front(), dt = 0.0;
    if (k > 0) {
      const Vec2 start = first_angles(r.motion);
      for (int j = 0; j < 2; ++j) shift[j] = kTwoPi * std::round((end[j] - start[j]) / kTwoPi);
      if (((start + shift) - end).cwiseAbs().maxCoeff() > kJoinAngle)
        throw InputError("join: part " + std::to_string(k + 1) + " starts at angles (" +
                         num(start[0]) + ", " + num(start[1]) + ") rad, not where part " +
                         std::to_string(k) + " ended (" + num(end[0]) + ", " + num(end[1]) +
                         ") rad: the two do not meet");
      ds += builder.s_end();
      dt = builder.t_end();
    }
    t_start.push_back(dt);
    builder.append(r.motion, ds, dt, shift);
    end = last_angles(r.motion) + shift;
    for (std::size_t i = k == 0 ? 0 : 1; i < r.problem.knots.size(); ++i) {
      knots.push_back(r.problem.knots[i]);
      knot_angles.push_back(r.knot_angles[i] + shift);
      knot_times.push_back(r.knot_times[i] + dt);
    }
    if (const auto& g = r.problem.geometry; g && geometric) {
      for (std::size_t i = k == 0 ? 0 : 1; i < g->knot_arc_lengths().size(); ++i)
        sigma.push_back(g->knot_arc_lengths()[i] + sigma_base);
      sigma_base += g->length();
    } else {
      geometric = false;
    }
    if (parts[k].dwell > 0.0) builder.rest(parts[k].dwell);
    if (r.max_path_deviation) deviation = std::max(deviation.value_or(0.0), *r.max_path_deviation);
    refinements = std::max(refinements, r.path_refinements);
    if (r.problem.speed_limit != cap) cap.reset();
    // A part keeps its own clock and path parameter, and the joined angles.
    for (auto& angle : r.knot_angles) angle += shift;
    for (std::size_t j = 0; j < 2; ++j)
      if (shift[static_cast<Eigen::Index>(j)] != 0.0) {
        auto pieces = r.motion.path[j].coefficients();
        for (auto& piece : pieces) piece[3] += shift[static_cast<Eigen::Index>(j)];
        r.motion.path[j] = CubicSpline::from_pieces(r.motion.path[j].x(), std::move(pieces));
      }
  }
  const double tolerance = parts.front().result.checks.tolerance;
  whole.knots = std::move(knots);
  whole.profile = joined_profile(parts);
  whole.arc_length_profile.reset();
  whole.speed_limit = cap;
  if (whole.geometry && geometric && sigma.size() == whole.knots.size())
    whole.geometry->set_knots(whole.knots, std::move(sigma));
  Result joined;
  joined.method = parts.front().result.method;
  joined.options = parts.front().result.options;
  joined.motion = builder.motion();
  joined.duration = joined.motion.duration();
  joined.knot_angles = std::move(knot_angles);
  joined.knot_times = std::move(knot_times);
  joined.knot_speed_error = joined_speed_error(parts);
  joined.max_path_deviation = deviation;
  joined.path_refinements = refinements;
  double arc_before = 0.0;  // [m] the tip's arc length before each part
  const bool waits = std::any_of(parts.begin(), parts.end(),
                                 [](const JoinPart& p) { return !p.result.cell_waits.empty(); });
  for (const auto& part : parts) {  // already on the joined clock (Problem::cell_time)
    const Result& r = part.result;
    for (CellWait w : r.cell_waits) {
      w.s += arc_before;
      joined.cell_waits.push_back(w);
    }
    joined.cell_delay += r.cell_delay;
    if (waits && &part != &parts.back())
      arc_before += tip_arc_length(r.problem.arm, r.motion, r.duration);
  }
  joined.problem = std::move(whole);
  out = std::move(joined);
  out.details = JoinedDetails{};
  if (as_moves)
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const Result& r = parts[k].result;
      std::vector<MoveSpan> spans = parts[k].moves;
      if (spans.empty()) spans.push_back({0.0, r.duration, binding_limit(r), r.max_path_deviation});
      for (std::size_t i = 0; i < spans.size(); ++i) {
        MoveRecord m;
        m.index = out.moves.size();
        m.t_start = t_start[k] + spans[i].t_start;
        m.t_end = t_start[k] + spans[i].t_end;
        // Blended moves go on into the next: only the last of a part rests.
        m.dwell = i + 1 == spans.size() ? parts[k].dwell : 0.0;
        m.arm = r.problem.arm;
        m.payload_range = r.problem.payload_range;
        m.binding_limit = spans[i].binding_limit;
        m.max_path_deviation = spans[i].max_path_deviation;
        out.moves.push_back(std::move(m));
      }
    }
  finish_joined(parts, tolerance, out);
  check_position_limits(out);
  auto& details = std::any_cast<JoinedDetails&>(out.details);
  details.t_start = std::move(t_start);
  for (auto& p : parts) details.parts.push_back(std::move(p.result));
}

}  // namespace twolink::detail
