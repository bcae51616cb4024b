#include <twolink/path.hpp>

#include "check.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace twolink {

using detail::num;

std::vector<Vec2> knots_from_arcs(const std::vector<EllipticalArc>& arcs) {
  if (arcs.empty()) throw InputError("path.arcs: needs at least one arc");
  // Knots of consecutive arcs must join: a gap means a mistyped angle or centre.
  constexpr double kJoinTolerance = 1e-9;  // [m]
  std::vector<Vec2> knots;
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    const auto& arc = arcs[a];
    const std::string item = "path.arcs[" + std::to_string(a) + "]";
    detail::require_finite(item + ".center[0]", arc.center[0]);
    detail::require_finite(item + ".center[1]", arc.center[1]);
    detail::require_positive(item + ".axes[0]", arc.axes[0]);
    detail::require_positive(item + ".axes[1]", arc.axes[1]);
    detail::require_finite(item + ".from_deg", arc.from_deg);
    detail::require_finite(item + ".to_deg", arc.to_deg);
    if (arc.intervals < 1)
      throw InputError(item + ".intervals must be at least 1, got " +
                       std::to_string(arc.intervals));
    for (int k = 0; k <= arc.intervals; ++k) {
      const double deg = arc.from_deg + (arc.to_deg - arc.from_deg) * k / arc.intervals;
      const double theta = deg * std::numbers::pi / 180.0;
      const Vec2 p{arc.center[0] + arc.axes[0] * std::cos(theta),
                   arc.center[1] + arc.axes[1] * std::sin(theta)};
      if (k == 0 && !knots.empty()) {
        const double gap = (p - knots.back()).norm();
        if (gap > kJoinTolerance)
          throw InputError(item + " starts at (y=" + num(p[0]) + ", z=" + num(p[1]) +
                           ") but the previous arc ends at (y=" + num(knots.back()[0]) +
                           ", z=" + num(knots.back()[1]) + "): gap " + num(gap) + " m");
        continue;  // the shared knot appears once
      }
      knots.push_back(p);
    }
  }
  return knots;
}

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

double parse_number(const std::string& field, const std::string& where) {
  const std::string text = trim(field);
  if (text.empty()) throw InputError(where + ": empty value");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE)
    throw InputError(where + ": '" + text + "' is not a number");
  if (!std::isfinite(value)) throw InputError(where + ": '" + text + "' is not finite");
  return value;
}

}  // namespace

std::vector<Vec2> read_knots_csv(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError("knots file '" + file + "' is a folder, not a file");
  std::ifstream in(file);
  if (!in)
    throw InputError("knots file '" + file + "' cannot be read: " + std::strerror(errno));
  std::string line;
  int line_number = 0;
  bool header_seen = false;
  std::vector<Vec2> knots;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string where = file + ":" + std::to_string(line_number);
    const std::string text = trim(line);
    if (text.empty()) continue;
    if (!header_seen) {
      std::string compact;
      for (char ch : text)
        if (ch != ' ' && ch != '\t') compact += ch;
      if (compact != "y,z")
        throw InputError(where + ": expected the header 'y,z', got '" + text + "'");
      header_seen = true;
      continue;
    }
    const auto comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
      throw InputError(where + ": expected 2 values 'y,z', got '" + text + "'");
    knots.emplace_back(parse_number(text.substr(0, comma), where + " (y)"),
                       parse_number(text.substr(comma + 1), where + " (z)"));
  }
  if (!header_seen) throw InputError("knots file '" + file + "' is empty (expected header 'y,z')");
  return knots;
}

void validate_knots(const std::vector<Vec2>& knots) {
  if (knots.size() < 2)
    throw InputError("path: needs at least 2 knots, got " + std::to_string(knots.size()));
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const auto item = [i] { return "knot " + std::to_string(i + 1); };  // only built on error
    if (!std::isfinite(knots[i][0]) || !std::isfinite(knots[i][1]))
      throw InputError(item() + " (y=" + num(knots[i][0]) + ", z=" + num(knots[i][1]) +
                       ") is not finite");
    if (i > 0 && knots[i] == knots[i - 1])
      throw InputError(item() + " (y=" + num(knots[i][0]) + ", z=" + num(knots[i][1]) +
                       ") coincides with knot " + std::to_string(i));
  }
}

double polyline_length(const std::vector<Vec2>& knots) {
  double length = 0.0;
  for (std::size_t i = 1; i < knots.size(); ++i) length += (knots[i] - knots[i - 1]).norm();
  return length;
}

}  // namespace twolink
