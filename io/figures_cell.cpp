// The cell in the figures: the obstacles' outlines (a moving one where it is at
// each drawn pose's time), the link capsules and tool disc of the drawn poses,
// and the clearance against time with the clearance the cell keeps.
#include "figure_script.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <optional>

namespace twolink::io::figures {

namespace {

// Points along a circle's outline.
constexpr int kOutlinePoints = 72;

void circle_outline(Data& d, const Vec2& c, double r) {
  for (int k = 0; k <= kOutlinePoints; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kOutlinePoints;
    d.row({c[0] + r * std::cos(a), c[1] + r * std::sin(a)});
  }
  d.gap();
}

// A capsule's outline about the segment a-b: two half circles joined by lines.
void capsule_outline(Data& d, const Vec2& a, const Vec2& b, double r) {
  const double heading = std::atan2(b[1] - a[1], b[0] - a[0]);
  const int half = kOutlinePoints / 2;
  for (int k = 0; k <= half; ++k) {  // around b, from its right side to its left
    const double u = heading - std::numbers::pi / 2.0 + std::numbers::pi * k / half;
    d.row({b[0] + r * std::cos(u), b[1] + r * std::sin(u)});
  }
  for (int k = 0; k <= half; ++k) {  // around a, back to the right side
    const double u = heading + std::numbers::pi / 2.0 + std::numbers::pi * k / half;
    d.row({a[0] + r * std::cos(u), a[1] + r * std::sin(u)});
  }
  const double u = heading - std::numbers::pi / 2.0;
  d.row({b[0] + r * std::cos(u), b[1] + r * std::sin(u)});
  d.gap();
}

// The obstacle's outline at time t, each row led by `lead` when given (the
// animation's frame).
void obstacle_outline(Data& d, const Obstacle& o, double t, std::optional<double> lead = {}) {
  const Vec2 offset = o.offset_at(t);
  const auto row = [&](const Vec2& p) {
    if (lead)
      d.row({*lead, p[0] + offset[0], p[1] + offset[1]});
    else
      d.row({p[0] + offset[0], p[1] + offset[1]});
  };
  if (const auto* c = std::get_if<CircleShape>(&o.shape)) {
    for (int k = 0; k <= kOutlinePoints; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kOutlinePoints;
      row(c->center + c->radius * Vec2(std::cos(a), std::sin(a)));
    }
  } else {
    const auto& points = std::get<PolygonShape>(o.shape);
    for (const Vec2& p : points) row(p);
    row(points.front());
  }
  d.gap();
}

}  // namespace

std::string cell_path_blocks(Data& d, const PlanFolder& p, const std::vector<std::size_t>& poses) {
  if (!p.cell) return "";
  const Cell& cell = *p.cell;
  const auto& phi1 = p.knots.col("phi1");
  const auto& phi2 = p.knots.col("phi2");
  const auto& times = p.knots.col("t");
  d.begin("obstacles", "y z (each obstacle's outline; a moving one at each drawn pose's time)");
  bool moving = false;
  for (const Obstacle& o : cell.obstacles) {
    if (!o.moves()) {
      obstacle_outline(d, o, 0.0);
      continue;
    }
    moving = true;
    for (const std::size_t i : poses) obstacle_outline(d, o, times[i]);
  }
  d.row({0.0, 0.0});  // a block is never empty
  d.begin("capsules", "y z (link capsules and tool disc of each drawn pose)");
  for (const std::size_t i : poses) {
    const Vec2 elbow(p.l1 * std::cos(phi1[i]), p.l1 * std::sin(phi1[i]));
    const Vec2 tip = elbow + p.l2 * Vec2(std::cos(phi1[i] + phi2[i]), std::sin(phi1[i] + phi2[i]));
    if (cell.link_radius[0] > 0.0) capsule_outline(d, Vec2::Zero(), elbow, cell.link_radius[0]);
    if (cell.link_radius[1] > 0.0) capsule_outline(d, elbow, tip, cell.link_radius[1]);
    if (cell.tool() > 0.0) circle_outline(d, tip, cell.tool());
  }
  d.row({0.0, 0.0});
  return "  '' index '[obstacles]' using 1:2 with lines lw 2 lc rgb \"#b2182b\" title " +
         q(moving ? "obstacles (at the poses' times)" : "obstacles") +
         ", \\\n  '' index '[capsules]' using 1:2 with lines lw 1 lc rgb \"#2166ac\" title "
         "\"link capsules, tool\", \\\n";
}

std::string cell_animation_block(Data& d, const PlanFolder& p,
                                 const std::vector<double>& frame_times) {
  if (!p.cell || p.cell->obstacles.empty()) return "";
  d.begin("obstacles", "frame y z (frame -1: a fixed obstacle, drawn in every frame)");
  for (const Obstacle& o : p.cell->obstacles) {
    if (!o.moves()) {
      obstacle_outline(d, o, 0.0, -1.0);
      continue;
    }
    for (std::size_t k = 0; k < frame_times.size(); ++k)
      obstacle_outline(d, o, frame_times[k], static_cast<double>(k));
  }
  // Read from the file in each frame: a datablock would drop the gaps between outlines.
  return "  'motion.dat' index '[obstacles]' using ($1 < 0 || $1 == i ? $2 : NaN):3 with lines "
         "lc rgb \"#b2182b\" lw 2 title \"obstacles\", \\\n";
}

Figure clearance_figure(const PlanFolder& p) {
  Figure f{"clearance", "the least distance between the arm and the obstacles, against time"};
  series(f.data, "final", p.trajectory, {"t", "clearance"});
  const double t_end = time_span(p);
  f.data.begin("required", "t clearance (cell.clearance)");
  f.data.row({0.0, p.cell->clearance});
  f.data.row({t_end, p.cell->clearance});
  std::string b = title("Clearance", "", p);
  b += time_axis(t_end);
  b += "set ylabel \"least distance to the obstacles [m]\"\nset key at screen key_x, graph 1 left "
       "top\n";
  b += "plot 'clearance.dat' index '[final]' using 1:2 with lines ls 5 title " +
       q("clearance, " + p.final_name()) +
       ", \\\n  '' index '[required]' using 1:2 with lines ls 11 title " +
       q(fmt::format("cell.clearance = {} m", num(p.cell->clearance))) + "\n";
  f.body = b;
  return f;
}

}  // namespace twolink::io::figures
