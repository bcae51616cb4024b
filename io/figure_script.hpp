// Internal to the figures: the pieces every figure is built from (a gnuplot data
// file of named blocks, a script run once per output format, the shared style),
// and the builders of each figure (figures.cpp, figures_speed_fit.cpp,
// figures_motion.cpp, paper_report.cpp).
#pragma once

#include <twolink/io/figures.hpp>
#include <twolink/io/plan_folder_reader.hpp>

#include <array>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace twolink::io::figures {

/// The shortest round-trip form of v.
std::string num(double v);
/// v with `digits` decimals.
std::string fixed(double v, int digits);
/// gnuplot's double-quoted string for text (enhanced-text markup allowed); a
/// newline becomes gnuplot's \n.
std::string q(const std::string& text);

/// A gnuplot data file of named blocks: "# [name] columns", separated by two
/// blank lines, selected with `index "[name]"`.
class Data {
 public:
  void begin(std::string_view name, std::string_view columns);
  void row(std::initializer_list<double> values);
  void labelled_row(std::initializer_list<double> values, const std::string& label);
  void raw_row(const std::string& line) { text_ += line + '\n'; }
  void gap() { text_ += '\n'; }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/// Row indices of a series thinned to at most `max_points`, first and last kept.
std::vector<std::size_t> thinned(std::size_t n, std::size_t max_points = 4000);
/// Columns of a table as one block, thinned.
void series(Data& d, std::string_view name, const CsvColumns& t,
            std::initializer_list<std::string_view> cols);
/// A horizontal line at +v and -v over [0, t_end], as two segments.
void limit_lines(Data& d, std::string_view name, double v, double t_end);
/// Largest finite |x|, 0 for none.
double max_abs(const std::vector<double>& v);
/// A y range for a log axis with some room around the positive values.
std::string log_range(const std::vector<double>& values);

/// style.gp, loaded by every script.
std::string_view style_gp();

struct Figure {
  Figure(std::string name_, std::string description_, int width_ = 1000, int height_ = 560)
      : name(std::move(name_)), description(std::move(description_)), width(width_),
        height(height_) {}
  std::string name;
  std::string description;
  int width;
  int height;
  Data data;
  std::string body;  // run once per output format
};

/// NAME.gp of a figure: the style, then the body once for png and once for svg.
std::string script_of(const Figure& f);

/// "N = 61 knots, final t_f = 31.90 s"
std::string context(const PlanFolder& p);
/// `set title` of a figure: what, then the context and the paper's figure.
std::string title(const std::string& what, const std::string& paper_ref, const PlanFolder& p);
/// The time axis from 0 to t_end.
std::string time_axis(double t_end);
/// The figures' time range: the plan's duration, or the longer of the initial
/// and final durations for a paper plan.
double time_span(const PlanFolder& p);
/// Keys: "initial, t_f = ... s", "final, t_f = ... s" (or "time-optimal, ...").
std::string initial_title(const PlanFolder& p);
std::string final_title(const PlanFolder& p);

/// Throws std::runtime_error unless each of `names` is a non-empty file in `dir`.
void require_files(const std::filesystem::path& dir, const std::vector<std::string>& names);
/// Writes one figure's script and data into `dir`, draws it, and lists the files
/// in `result` (prefixed with `prefix`).
void draw(const std::filesystem::path& gnuplot, const std::filesystem::path& dir, const Figure& f,
          PlotResult& result, const std::string& prefix);

// ---- The figures --------------------------------------------------------------
Figure path_figure(const PlanFolder& p);
Figure angles_figure(const PlanFolder& p);
Figure velocities_figure(const PlanFolder& p);
Figure accelerations_figure(const PlanFolder& p);
Figure jerks_figure(const PlanFolder& p);
Figure torques_figure(const PlanFolder& p);
Figure tip_speed_figure(const PlanFolder& p);
/// The speed fit (a paper plan with a profile only).
Figure iterations_figure(const PlanFolder& p);
Figure norm_figure(const PlanFolder& p, bool error);
/// With a cell (p.cell): the obstacles and the poses' capsules as data blocks of
/// the path figure, and the plot lines that draw them ("" without a cell).
std::string cell_path_blocks(Data& d, const PlanFolder& p, const std::vector<std::size_t>& poses);
/// With obstacles: their outlines in every frame of the animation (a moving one
/// where it is at each frame's time) and the plot line, taking the frame from
/// gnuplot's `i` ("" without obstacles).
std::string cell_animation_block(Data& d, const PlanFolder& p,
                                 const std::vector<double>& frame_times);
/// The clearance against time (a plan with obstacles only).
Figure clearance_figure(const PlanFolder& p);
/// The profile breakpoints at their final times, for the speed figures.
void profile_blocks(Data& d, const PlanFolder& p, double top, double t_span);

/// The arm following the plan: motion.dat and motion.gp.
struct Animation {
  Data data;
  std::string script;
};
Animation animation(const PlanFolder& p);

}  // namespace twolink::io::figures
