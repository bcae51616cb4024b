#include <twolink/io/plan_folder_reader.hpp>

#include "config_reader.hpp"

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/plan_folder.hpp>

#include <twolink/types.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string_view>

namespace twolink::io {

namespace fs = std::filesystem;
using nlohmann::json;
namespace pf = plan_folder;

namespace {

json read_json(const fs::path& file) {
  try {
    // plan.json's "trajectory" repeats trajectory.csv: skipped, not built as a tree.
    return json::parse(read_text(file), [](int depth, json::parse_event_t event, json& parsed) {
      return !(depth == 1 && event == json::parse_event_t::key && parsed == "trajectory");
    });
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

/// A JSON file and its name, for messages.
struct JsonFile {
  json j;
  std::string file;

  bool has(const std::string& pointer) const { return j.contains(json::json_pointer(pointer)); }
  const json& at(const std::string& pointer) const {
    if (!has(pointer)) throw InputError(file + " has no " + pointer);
    return j.at(json::json_pointer(pointer));
  }
  bool is_null(const std::string& pointer) const { return at(pointer).is_null(); }
  double number(const std::string& pointer) const {
    const json& v = at(pointer);
    if (!v.is_number()) throw InputError(file + ": " + pointer + " is not a number");
    return v.get<double>();
  }
  std::array<double, 2> pair(const std::string& pointer) const {
    const json& v = at(pointer);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw InputError(file + ": " + pointer + " is not a pair of numbers");
    return {v[0].get<double>(), v[1].get<double>()};
  }
  std::string string(const std::string& pointer) const {
    const json& v = at(pointer);
    if (!v.is_string()) throw InputError(file + ": " + pointer + " is not a string");
    return v.get<std::string>();
  }
};

JsonFile read_json_file(const fs::path& file) { return {read_json(file), file.string()}; }

/// The files without which a folder is not a plan folder at all.
bool is_core(std::string_view file) {
  return file == pf::kSummary.name || file == pf::kTrajectory.name || file == pf::kKnots.name;
}

/// The files `twolink plot` added to the plan folder (figure data).
bool is_figure_data(std::string_view file) {
  return file == pf::kPlan.name || file == pf::kInitialTrajectory.name ||
         file == pf::kIterationKnots.name;
}

// The files summary.json lists; a folder written before it listed them holds
// the common files and, of the paper's method, its three stage tables.
std::vector<std::string> listed_files(const JsonFile& summary, const std::string& method) {
  std::vector<std::string> files;
  if (summary.has("/files")) {
    const json& list = summary.at("/files");
    if (!list.is_array()) throw InputError(summary.file + ": /files is not a list");
    for (const auto& f : list) {
      if (!f.is_string() || f.get<std::string>().find('/') != std::string::npos)
        throw InputError(summary.file + ": /files holds " + f.dump() + ", not a file name");
      files.push_back(f.get<std::string>());
    }
    return files;
  }
  for (const pf::File& f : pf::common_files()) files.emplace_back(f.name);
  if (method == "paper")
    for (const pf::File* f : {&pf::kIterations, &pf::kInitialTrajectory, &pf::kIterationKnots})
      files.emplace_back(f->name);
  return files;
}

void require_files(const fs::path& dir, const std::string& method,
                   const std::vector<std::string>& files) {
  const std::string name = dir.string();
  for (const std::string& file : files) {
    if (fs::is_regular_file(dir / file)) continue;
    if (is_core(file) || file == pf::kIterations.name)
      throw InputError("'" + name + "' is not a plan folder (written by twolink plan): it has no " +
                       file);
    if (is_figure_data(file))
      throw InputError("plan folder '" + name + "' has no " + file +
                       ": it was written by a twolink without figure data; run twolink plan "
                       "again to write it");
    throw InputError(fmt::format("plan folder '{}' (method {}) has no {}: run twolink plan again "
                                 "to write it",
                                 name, method, file));
  }
}

bool lists(const std::vector<std::string>& files, const pf::File& f) {
  return std::find(files.begin(), files.end(), f.name) != files.end();
}

CsvColumns table(const fs::path& dir, const pf::File& f) {
  return read_csv_columns(dir / f.name, f.header);
}

}  // namespace

std::string PlanFolder::final_name() const { return final_label; }

PlanFolder read_plan_folder(const fs::path& dir) {
  const std::string name = dir.string();
  if (!fs::is_directory(dir))
    throw InputError("'" + name + "' is not a plan folder: no such folder");
  if (!fs::is_regular_file(dir / pf::kSummary.name))
    throw InputError("'" + name + "' is not a plan folder (written by twolink plan): it has no " +
                     std::string(pf::kSummary.name));
  const JsonFile summary = read_json_file(dir / pf::kSummary.name);
  const std::string method_name = summary.string("/method");
  if (method_name.empty()) throw InputError(summary.file + ": /method is empty");
  const auto files = listed_files(summary, method_name);
  require_files(dir, method_name, files);

  PlanFolder p;
  p.dir = dir;
  p.method = method_name;
  p.twolink_version = summary.has("/twolink_version") && summary.at("/twolink_version").is_string()
                          ? summary.string("/twolink_version")
                          : "?";
  const JsonFile plan = read_json_file(dir / pf::kPlan.name);
  if (plan.string("/method") != method_name)
    throw InputError(fmt::format("'{}': plan.json is of method {}, summary.json of method {}", name,
                                 plan.string("/method"), method_name));
  if (plan.has("/final_label")) p.final_label = plan.string("/final_label");
  p.trajectory = table(dir, pf::trajectory_file(summary.has("/moves"),
                                                summary.has("/final/min_clearance") &&
                                                    !summary.is_null("/final/min_clearance")));
  if (summary.has("/moves")) {
    const json& moves = summary.at("/moves");
    if (!moves.is_array()) throw InputError(summary.file + ": /moves is not a list");
    for (std::size_t k = 0; k < moves.size(); ++k) {
      const std::string at = "/moves/" + std::to_string(k);
      p.moves.push_back({summary.number(at + "/t_start"), summary.number(at + "/t_end"),
                         summary.number(at + "/dwell")});
    }
  }
  p.knots = table(dir, pf::kKnots);
  if (summary.has("/cell") && summary.at("/cell").is_object()) {
    // JSON is YAML: the cell as summary.json holds it reads as the `cell:` keys,
    // once the plan's own results beside them (the rests and the delay around
    // moving obstacles) are set aside.
    json cell = summary.at("/cell");
    cell.erase(pf::kCellWaits);
    cell.erase(pf::kCellDelay);
    const detail::Reader r(summary.file + " /cell");
    p.cell = detail::read_cell(r, YAML::Load(cell.dump()));
  }
  if (lists(files, pf::kInitialTrajectory)) p.initial = table(dir, pf::kInitialTrajectory);
  if (lists(files, pf::kIterations)) p.iterations = table(dir, pf::kIterations);
  if (lists(files, pf::kIterationKnots)) p.iteration_knots = table(dir, pf::kIterationKnots);
  if (lists(files, pf::kWaypoints)) p.waypoints = table(dir, pf::kWaypoints);

  p.l1 = plan.number("/arm/l1");
  p.l2 = plan.number("/arm/l2");
  if (!(p.l1 > 0.0) || !(p.l2 > 0.0))
    throw InputError(plan.file + ": link lengths must be positive");
  p.knot_count = static_cast<std::size_t>(plan.number("/knot_count"));
  p.final_tf = summary.number("/final/tf");
  p.final_max_velocity = summary.pair("/final/max_velocity");
  p.velocity_limit = summary.pair("/limits/velocity");
  p.acceleration_limit = summary.pair("/limits/acceleration");
  if (!plan.is_null("/limits/torque")) p.torque_limit = plan.pair("/limits/torque");
  if (summary.has("/limits/jerk") && !summary.is_null("/limits/jerk"))
    p.jerk_limit = summary.pair("/limits/jerk");
  if (!summary.is_null("/final/error_norm")) p.error_norm = summary.number("/final/error_norm");
  if (p.initial) {
    p.initial_tf = plan.number("/initial/tf");
    p.initial_max_velocity = summary.pair("/initial/max_velocity");
  }
  const json& profile = plan.at("/profile");
  if (!profile.is_null()) {
    const JsonFile prof{profile, plan.file + " /profile"};
    const json& bps = prof.at("/breakpoints");
    if (!bps.is_array()) throw InputError(plan.file + ": /profile/breakpoints is not a list");
    for (std::size_t i = 0; i < bps.size(); ++i) {
      const JsonFile bp{bps[i], fmt::format("{} /profile/breakpoints/{}", plan.file, i)};
      p.breakpoints.push_back(
          {static_cast<int>(bp.number("/knot")), bp.number("/speed"), bp.number("/t_final")});
    }
    p.has_profile = !p.breakpoints.empty();
  }
  if (summary.has("/speed_fit") && !summary.is_null("/speed_fit"))
    p.best_iteration = static_cast<int>(summary.number("/speed_fit/best_iteration"));

  if (p.knots.rows() != p.knot_count || p.knot_count < 2)
    throw InputError(fmt::format("{}: knots.csv has {} knots, plan.json says {}", name,
                                 p.knots.rows(), p.knot_count));
  for (const auto& bp : p.breakpoints)
    if (bp.knot < 1 || static_cast<std::size_t>(bp.knot) > p.knot_count)
      throw InputError(fmt::format("{}: profile breakpoint at knot {}, the plan has {} knots",
                                   plan.file, bp.knot, p.knot_count));
  if (p.trajectory.rows() < 2) throw InputError("'" + name + "': trajectory.csv needs 2 samples");
  if (p.initial && p.initial->rows() < 2)
    throw InputError("'" + name + "': initial_trajectory.csv needs 2 samples");
  if (p.has_speed_fit() && (!p.iterations || !p.iteration_knots))
    throw InputError(summary.file + ": /speed_fit is set, but the folder lists no speed-fit "
                                    "iterations (iterations.csv, iteration_knots.csv)");
  // A plan with a speed fit has its iterations.
  if (p.has_speed_fit() && (p.iterations->rows() == 0 || p.iteration_knots->rows() == 0))
    throw InputError("'" + name + "' has a speed fit but no speed-fit iterations");
  return p;
}

}  // namespace twolink::io
