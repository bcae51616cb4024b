#include <twolink/io/viewer.hpp>

#include <twolink/io/simulation_io.hpp>

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/plan_folder.hpp>
#include <twolink/io/plan_folder_reader.hpp>

#include <twolink/cell.hpp>
#include <twolink/types.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <variant>
#include <vector>

namespace twolink::io {

namespace detail {
// The page's template, built from viewer/ by cmake/embed_viewer.cmake.
extern const std::string_view kViewerTemplate;
}  // namespace detail

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
namespace pf = plan_folder;

// Where the template takes the data; the build checks that it is there exactly once.
constexpr std::string_view kDataMarker = "@DATA@";
// The last sample is the duration itself (result.hpp, sample_times); a rewritten
// file may round it in its last digits.
constexpr double kEndTimeTolerance = 1e-9;  // [s]

// The columns the page needs exactly (shown at a sample, interpolated in between).
constexpr std::string_view kFloat64Columns[] = {"t",      "phi1",   "phi2", "dphi1", "dphi2",
                                                "ddphi1", "ddphi2", "y",    "z"};
// The columns only plotted: float32 is far below what a plot resolves.
constexpr std::string_view kFloat32Columns[] = {"dddphi1", "dddphi2", "speed", "tau1", "tau2"};

template <typename Float>
void append_le(std::string& bytes, Float value) {
  using Bits = std::conditional_t<sizeof(Float) == 8, std::uint64_t, std::uint32_t>;
  const auto bits = std::bit_cast<Bits>(value);
  for (std::size_t k = 0; k < sizeof(Bits); ++k)
    bytes.push_back(static_cast<char>((bits >> (8 * k)) & 0xffU));
}

json column(const std::vector<double>& values, bool float64) {
  std::string bytes;
  bytes.reserve(values.size() * (float64 ? 8 : 4));
  for (double v : values) {
    if (float64)
      append_le(bytes, v);
    else
      append_le(bytes, static_cast<float>(v));
  }
  return {{"dtype", float64 ? "float64" : "float32"}, {"base64", detail::base64(bytes)}};
}

/// summary.json, with messages naming it.
struct Summary {
  json j;
  std::string file;

  const json* find(const std::string& pointer) const {
    const json::json_pointer ptr(pointer);
    return j.contains(ptr) && !j.at(ptr).is_null() ? &j.at(ptr) : nullptr;
  }
  double number(const std::string& pointer) const {
    const json* v = find(pointer);
    if (!v || !v->is_number() || !std::isfinite(v->get<double>()))
      throw InputError(file + ": " + pointer + " is missing or not a finite number");
    return v->get<double>();
  }
  std::array<double, 2> pair(const std::string& pointer) const {
    const json* v = find(pointer);
    if (!v || !v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number())
      throw InputError(file + ": " + pointer + " is missing or not a pair of numbers");
    return {(*v)[0].get<double>(), (*v)[1].get<double>()};
  }
  std::string string(const std::string& pointer) const {
    const json* v = find(pointer);
    if (!v || !v->is_string())
      throw InputError(file + ": " + pointer + " is missing or not a string");
    return v->get<std::string>();
  }
};

Summary read_summary(const fs::path& dir) {
  const fs::path file = dir / pf::kSummary.name;
  try {
    return {json::parse(read_text(file)), file.string()};
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

// Times strictly increasing from 0 to the duration, and every column the page needs
// filled: a file that says otherwise was not written by twolink plan.
void check_trajectory(const CsvColumns& trajectory, double duration) {
  const std::string& file = trajectory.file;
  for (const auto& name : trajectory.header) {
    if (name == "profile_speed") continue;  // empty without a profile
    const auto& values = trajectory.col(name);
    for (std::size_t r = 0; r < values.size(); ++r)
      if (!std::isfinite(values[r]))
        throw InputError(fmt::format("{} line {}: {} is empty", file, r + 2, name));
  }
  const auto& t = trajectory.col("t");
  if (t.front() != 0.0)
    throw InputError(fmt::format("{} line 2: the first sample is at t = {} s, not 0", file, t[0]));
  for (std::size_t r = 1; r < t.size(); ++r)
    if (!(t[r] > t[r - 1]))
      throw InputError(fmt::format("{} line {}: t = {} s does not follow t = {} s", file, r + 2,
                                   t[r], t[r - 1]));
  if (std::abs(t.back() - duration) > kEndTimeTolerance)
    throw InputError(fmt::format("{} ends at t = {} s, but summary.json final.tf is {} s", file,
                                 t.back(), duration));
}

// The limit the plan comes closest to (peak / limit), and the sample where it peaks.
json binding_limit(const Summary& s, const CsvColumns& trajectory) {
  struct Candidate {
    std::string quantity;
    int joint;  // 1 or 2; 0 for the tip speed
    double ratio, value, limit;
    std::string column;
  };
  std::vector<Candidate> candidates;
  const auto joints = [&](const std::string& quantity, const std::string& limit_key,
                          const std::string& max_key, const std::string& prefix) {
    const std::string ratio_key = "/final/" + quantity + "_ratio";
    if (!s.find("/limits/" + limit_key) || !s.find(ratio_key)) return;
    const auto limit = s.pair("/limits/" + limit_key);
    const auto ratio = s.pair(ratio_key);
    const auto peak = s.pair("/final/" + max_key);
    for (int j = 0; j < 2; ++j)
      candidates.push_back(
          {quantity, j + 1, ratio[j], peak[j], limit[j], prefix + std::to_string(j + 1)});
  };
  joints("velocity", "velocity", "max_velocity", "dphi");
  joints("acceleration", "acceleration", "max_acceleration", "ddphi");
  joints("jerk", "jerk", "max_jerk", "dddphi");
  joints("torque", "torque", "max_torque", "tau");
  if (s.find("/speed_limit") && s.find("/final/max_tip_speed")) {
    const double cap = s.number("/speed_limit");
    const double peak = s.number("/final/max_tip_speed");
    if (cap > 0.0) candidates.push_back({"tip speed", 0, peak / cap, peak, cap, "speed"});
  }
  if (candidates.empty()) return nullptr;
  const Candidate* best = &candidates.front();
  for (const auto& c : candidates)
    if (c.ratio > best->ratio) best = &c;
  const auto& t = trajectory.col("t");
  const auto& values = trajectory.col(best->column);
  std::size_t at = 0;
  for (std::size_t r = 1; r < values.size(); ++r)
    if (std::abs(values[r]) > std::abs(values[at])) at = r;
  return {{"quantity", best->quantity}, {"joint", best->joint}, {"ratio", best->ratio},
          {"value", best->value},       {"limit", best->limit}, {"t", t[at]}};
}

json limits_of(const Summary& s, const PlanFolder& p) {
  const auto optional_pair = [](const std::optional<std::array<double, 2>>& v) {
    return v ? json::array({(*v)[0], (*v)[1]}) : json(nullptr);
  };
  json limits = {{"velocity", p.velocity_limit},
                 {"acceleration", p.acceleration_limit},
                 {"jerk", optional_pair(p.jerk_limit)},
                 {"torque", optional_pair(p.torque_limit)},
                 {"speed", nullptr}};
  if (s.find("/speed_limit")) limits["speed"] = s.number("/speed_limit");
  if (s.find("/limits/position"))
    limits["position"] = {s.pair("/limits/position/0"), s.pair("/limits/position/1")};
  return limits;
}

json pair_json(const Vec2& v) { return json::array({v[0], v[1]}); }

// The cell as the page draws it (viewer/README.md): the bodies' radii, the required
// clearance, each obstacle's shape and motion law (the page evaluates it as
// ObstacleMotion::offset_at does), and what the plan found: the closest approach
// and, with moving obstacles, the rests.
json cell_of(const Summary& s, const Cell& cell) {
  json obstacles = json::array();
  for (const Obstacle& o : cell.obstacles) {
    json j = {{"name", o.name}};
    if (const auto* circle = std::get_if<CircleShape>(&o.shape)) {
      j["circle"] = {{"center", pair_json(circle->center)}, {"radius", circle->radius}};
    } else {
      json points = json::array();
      for (const Vec2& p : std::get<PolygonShape>(o.shape)) points.push_back(pair_json(p));
      j["polygon"] = points;
    }
    if (o.motion && o.motion->velocity)
      j["motion"] = {{"velocity", pair_json(*o.motion->velocity)}};
    if (o.motion && !o.motion->velocity) j["motion"] = {{"waypoints", o.motion->waypoints}};
    obstacles.push_back(j);
  }
  json out = {{"link_radius", pair_json(cell.link_radius)},
              {"tool_radius", cell.tool()},
              {"clearance", cell.clearance},
              {"obstacles", obstacles},
              {"min_clearance", nullptr}};
  if (s.find("/final/min_clearance")) {
    const std::string at = "/final/min_clearance";
    out["min_clearance"] = {{"distance", s.number(at + "/distance")},
                            {"obstacle", s.string(at + "/obstacle")},
                            {"body", s.string(at + "/body")},
                            {"t", s.number(at + "/t")},
                            {"s", s.number(at + "/s")}};
  }
  if (const json* waits = s.find("/cell/waits")) {
    if (!waits->is_array()) throw InputError(s.file + ": /cell/waits is not a list");
    out["waits"] = json::array();
    for (std::size_t k = 0; k < waits->size(); ++k) {
      const std::string at = "/cell/waits/" + std::to_string(k);
      const double from = s.number(at + "/t_start");
      const double to = s.number(at + "/t_end");
      if (!(to >= from))
        throw InputError(
            fmt::format("{}: {}/t_end = {} s is before t_start = {} s", s.file, at, to, from));
      out["waits"].push_back({{"t_start", from}, {"t_end", to}, {"s", s.number(at + "/s")}});
    }
    out["delay_s"] = s.number("/cell/delay_s");
  }
  return out;
}

// JSON inside a <script> element: "</script>" would end it early and "<!--" change
// how the rest is parsed, and no string may spell an http(s):// address. '<' and '/'
// occur only inside strings, where "\u003c" and "\/" are the same characters.
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size() + text.size() / 32);
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else if (c == '/')
      out += "\\/";
    else
      out += c;
  }
  return out;
}

}  // namespace

namespace detail {

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  const auto byte = [&](std::size_t k) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k]));
  };
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t n = byte(i) << 16U | byte(i + 1) << 8U | byte(i + 2);
    for (int shift : {18, 12, 6, 0}) out += kAlphabet[(n >> shift) & 63U];
  }
  if (const std::size_t left = bytes.size() - i; left > 0) {
    const std::uint32_t n = byte(i) << 16U | (left == 2 ? byte(i + 1) << 8U : 0U);
    out += kAlphabet[(n >> 18U) & 63U];
    out += kAlphabet[(n >> 12U) & 63U];
    out += left == 2 ? kAlphabet[(n >> 6U) & 63U] : '=';
    out += '=';
  }
  return out;
}

}  // namespace detail

std::string viewer_data_json(const fs::path& dir, const std::string& title) {
  const PlanFolder p = read_plan_folder(dir);
  const Summary s = read_summary(dir);
  check_trajectory(p.trajectory, p.final_tf);

  json samples = {{"count", p.trajectory.rows()}, {"columns", json::object()}};
  for (auto name : kFloat64Columns)
    samples["columns"][std::string(name)] = column(p.trajectory.col(name), true);
  for (auto name : kFloat32Columns)
    samples["columns"][std::string(name)] = column(p.trajectory.col(name), false);
  const auto& header = p.trajectory.header;
  if (std::find(header.begin(), header.end(), pf::kClearanceColumn) != header.end())
    samples["columns"][std::string(pf::kClearanceColumn)] =
        column(p.trajectory.col(pf::kClearanceColumn), true);  // state() shows it exactly
  const auto& profile = p.trajectory.col("profile_speed");
  if (p.has_profile ||
      std::any_of(profile.begin(), profile.end(), [](double v) { return std::isfinite(v); }))
    samples["columns"]["profile_speed"] = column(profile, false);

  json data;
  data["format"] = 1;
  data["title"] = title;
  data["twolink_version"] = p.twolink_version;
  data["method"] = p.method;
  data["variant"] = s.find("/optimal/jerk") ? json("jerk-limited") : json(nullptr);
  data["status"] = {{"code", s.string("/status/code")}, {"message", s.string("/status/message")}};
  const json* limits_ok = s.find("/final/limits_ok");
  data["limits_ok"] = limits_ok && limits_ok->is_boolean() && limits_ok->get<bool>();
  data["duration"] = p.final_tf;
  data["knot_count"] = p.knot_count;
  data["arm"] = {{"l1", p.l1}, {"l2", p.l2}};
  data["limits"] = limits_of(s, p);
  data["binding"] = binding_limit(s, p.trajectory);
  data["knots"] = {{"t", p.knots.col("t")}, {"y", p.knots.col("y")}, {"z", p.knots.col("z")}};
  data["samples"] = samples;
  if (p.cell) data["cell"] = cell_of(s, *p.cell);
  // `twolink simulate DIR` leaves the executed motion beside the plan: a ghost arm.
  if (fs::is_regular_file(dir / "simulation.csv")) {
    const CsvColumns sim = read_csv_columns(dir / "simulation.csv", kSimulationCsvHeader);
    data["simulation"] = {{"label", "simulated"},
                          {"columns",
                           {{"t", column(sim.col("t"), true)},
                            {"phi1", column(sim.col("phi1"), true)},
                            {"phi2", column(sim.col("phi2"), true)}}}};
  }
  return script_safe(data.dump());
}

std::string viewer_title(const fs::path& dir) {
  const fs::path clean = fs::absolute(dir).lexically_normal();
  return (clean.has_filename() ? clean.filename() : clean.parent_path().filename()).string();
}

std::string viewer_html(const fs::path& dir, const std::string& title) {
  const std::string data = viewer_data_json(dir, title.empty() ? viewer_title(dir) : title);
  const std::string_view page = detail::kViewerTemplate;
  const auto at = page.find(kDataMarker);
  if (at == std::string_view::npos)  // the build checks it; a guard against a stale build
    throw std::logic_error("the viewer template has no data marker");
  std::string html;
  html.reserve(page.size() + data.size());
  html.append(page.substr(0, at)).append(data).append(page.substr(at + kDataMarker.size()));
  return html;
}

fs::path write_viewer(const fs::path& dir, const std::optional<fs::path>& file,
                      const std::string& title) {
  // The plan folder first: a bad one is reported as such, whatever the target.
  const std::string html = viewer_html(dir, title);
  fs::path target = file ? *file : dir / pf::kViewer.name;
  std::error_code ec;
  if (fs::is_directory(target, ec))
    throw InputError("viewer output '" + target.string() + "' is a folder, not a file");
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec))
    throw InputError("cannot write '" + target.string() + "': folder '" + parent.string() +
                     "' does not exist");
  // Beside the target (same file system, so the rename is atomic), hidden.
  const fs::path temporary =
      parent / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  try {
    write_text(temporary, html);
    fs::rename(temporary, target);
  } catch (const fs::filesystem_error& e) {
    fs::remove(temporary, ec);
    throw InputError("cannot write '" + target.string() + "': " + e.code().message());
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
  return target;
}

}  // namespace twolink::io
