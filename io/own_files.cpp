// Which entries of a folder twolink wrote itself: a plan folder, the paper
// example's folder, or the figures/ folder of either. Anything else in them is the
// user's, and a folder holding it is not replaced without --overwrite.
#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/figures.hpp>
#include <twolink/io/paper_report.hpp>
#include <twolink/io/plan_folder.hpp>

#include <twolink/types.hpp>

#include <algorithm>
#include <array>
#include <cstring>
#include <string>
#include <vector>

namespace twolink::io {

namespace {

namespace fs = std::filesystem;
namespace pf = plan_folder;

// The plan folders `twolink paper -o` writes.
constexpr std::array<std::string_view, 3> kPaperPlans = {"paper-61", "paper-121", "optimal-61"};
constexpr std::string_view kPaperReport = "report.md";

bool is_figure_file(const std::string& name) {
  // figures/ is written atomically too: it carries the markers.
  if (name == "style.gp" || name == kPlanMarker || name == kTempMarker) return true;
  const auto dot = name.rfind('.');
  if (dot == std::string::npos) return false;
  const std::string stem = name.substr(0, dot);
  const std::string ext = name.substr(dot);
  if (stem == kAnimation) return ext == ".gif" || ext == ".gp" || ext == ".dat";
  const bool figure =
      stem == kPaperComparisonFigure || stem == kClearanceFigure ||
      std::find(kPlanFigures.begin(), kPlanFigures.end(), stem) != kPlanFigures.end();
  return figure && (ext == ".png" || ext == ".svg" || ext == ".gp" || ext == ".dat");
}

bool is_plan_file(const std::string& name) {
  for (const pf::File& f : pf::common_files())
    if (name == f.name) return true;
  // The built-in methods' report tables (the paper's stages).
  for (const pf::File* f : {&pf::kIterations, &pf::kInitialTrajectory, &pf::kIterationKnots})
    if (name == f->name) return true;
  if (name == pf::kJointTrajectory.name || name == kPlanMarker || name == kTempMarker) return true;
  return std::find(pf::kOtherOwnFiles.begin(), pf::kOtherOwnFiles.end(), name) !=
         pf::kOtherOwnFiles.end();
}

enum class Kind { top, plan, figures };

void collect(const fs::path& dir, const std::string& prefix, Kind kind,
             std::vector<std::string>& out) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec)
    throw InputError("folder '" + dir.string() + "' cannot be read: " + std::strerror(ec.value()));
  for (const auto& entry : it) {
    const std::string name = entry.path().filename().string();
    const std::string rel = prefix + name;
    std::error_code e;
    const auto status = entry.symlink_status(e);
    const bool is_dir = fs::is_directory(status);
    const bool is_file = fs::is_regular_file(status);
    if (kind == Kind::figures) {
      if (!is_file || !is_figure_file(name)) out.push_back(rel + (is_dir ? "/" : ""));
      continue;
    }
    if (is_file && (is_plan_file(name) || (kind == Kind::top && name == kPaperReport))) continue;
    if (is_dir && name == pf::kFiguresFolder) {
      collect(entry.path(), rel + "/", Kind::figures, out);
      continue;
    }
    if (is_dir && name == pf::kSimulationFolder) continue;
    if (is_dir && kind == Kind::top &&
        std::find(kPaperPlans.begin(), kPaperPlans.end(), name) != kPaperPlans.end()) {
      collect(entry.path(), rel + "/", Kind::plan, out);
      continue;
    }
    out.push_back(rel + (is_dir ? "/" : ""));
  }
}

}  // namespace

std::vector<std::string> foreign_entries(const fs::path& dir) {
  fs::path clean = fs::absolute(dir).lexically_normal();
  if (!clean.has_filename()) clean = clean.parent_path();
  const bool figures = clean.filename() == pf::kFiguresFolder && is_twolink_folder(clean);
  std::vector<std::string> out;
  collect(clean, "", figures ? Kind::figures : Kind::top, out);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace twolink::io
