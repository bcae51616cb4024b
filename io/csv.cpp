#include <twolink/io/csv.hpp>

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/limits.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace twolink::io {

namespace {

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

double parse_number(std::string_view field, const std::string& where, bool empty_is_nan) {
  if (field.empty() && empty_is_nan) return std::numeric_limits<double>::quiet_NaN();
  if (field.empty()) throw InputError(where + ": empty value");
  const std::string text(field);
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size())
    throw InputError(where + ": '" + text + "' is not a number");
  // ERANGE on underflow leaves a subnormal or zero, which is the number written.
  if (errno == ERANGE && std::abs(value) > 1.0)
    throw InputError(where + ": '" + text + "' is too large for a double");
  if (!std::isfinite(value)) throw InputError(where + ": '" + text + "' is not finite");
  return value;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

}  // namespace

CsvTable read_csv(std::string_view text, const std::string& source, const CsvRules& rules) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";  // UTF-8 byte order mark
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  CsvTable table;
  bool header_seen = false;
  std::size_t line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const auto newline = text.find('\n', start);
    const std::string_view raw = text.substr(
        start, newline == std::string_view::npos ? text.size() - start : newline - start);
    start = newline == std::string_view::npos ? text.size() : newline + 1;
    ++line_number;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(line_number);
    const auto fields = split(line);
    if (!header_seen && rules.no_header) {
      for (std::size_t c = 0; c < fields.size(); ++c)
        table.header.push_back("column " + std::to_string(c + 1));
      header_seen = true;
    }
    if (!header_seen) {
      for (const auto field : fields) table.header.emplace_back(field);
      if (!rules.header.empty() && table.header != rules.header) {
        // Name the first column that differs.
        const auto& want = rules.header;
        std::size_t c = 0;
        while (c < want.size() && c < table.header.size() && want[c] == table.header[c]) ++c;
        const std::string got = c < table.header.size() ? "'" + table.header[c] + "'" : "missing";
        const std::string expected = c < want.size() ? "'" + want[c] + "'" : "no column";
        throw InputError(where + ": expected the header '" + joined(want) + "', got '" +
                         std::string(line) + "' (column " + std::to_string(c + 1) + " is " + got +
                         ", expected " + expected + ")");
      }
      for (std::size_t c = 0; c < fields.size(); ++c)
        if (fields[c].empty())
          throw InputError(where + ": column " + std::to_string(c + 1) + " of the header '" +
                           std::string(line) + "' has no name");
      header_seen = true;
      continue;
    }
    const std::size_t width = table.header.size();
    if (fields.size() != width)
      throw InputError(where + ": expected " + std::to_string(width) + " values '" +
                       joined(table.header) + "', got '" + std::string(line) + "'");
    if (table.rows() == rules.max_rows)
      throw InputError(where + ": more than " + std::to_string(rules.max_rows) + " " +
                       rules.rows_are + " (the most twolink reads)");
    for (std::size_t c = 0; c < width; ++c)
      table.values.push_back(parse_number(
          fields[c], where + ": column " + std::to_string(c + 1) + " (" + table.header[c] + ")",
          rules.empty_is_nan));
  }
  if (!header_seen)
    throw InputError(source + " is empty (" +
                     (rules.header.empty() ? std::string("no header")
                                           : "expected the header '" + joined(rules.header) + "'") +
                     ")");
  return table;
}

const std::vector<double>& CsvColumns::col(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return columns[i];
  throw InputError(file + " has no column '" + std::string(name) + "'");
}

CsvColumns parse_csv_columns(const std::string& text, const std::string& file,
                             std::string_view header) {
  CsvRules rules;
  for (const auto name : split(header)) rules.header.emplace_back(name);
  rules.empty_is_nan = true;
  const CsvTable table = read_csv(text, file, rules);
  CsvColumns out;
  out.file = file;
  out.header = table.header;
  out.columns.assign(table.header.size(), {});
  for (auto& c : out.columns) c.reserve(table.rows());
  for (std::size_t r = 0; r < table.rows(); ++r)
    for (std::size_t c = 0; c < table.header.size(); ++c) out.columns[c].push_back(table.at(r, c));
  return out;
}

CsvColumns read_csv_columns(const std::filesystem::path& file, std::string_view header) {
  return parse_csv_columns(read_text(file), file.string(), header);
}

namespace {

// Whether the first non-blank line of `text` is all numbers: a file without a header.
bool starts_with_numbers(std::string_view text) {
  for (std::size_t start = 0; start < text.size();) {
    const auto newline = text.find('\n', start);
    const std::string_view line = trim(text.substr(
        start, newline == std::string_view::npos ? text.size() - start : newline - start));
    start = newline == std::string_view::npos ? text.size() : newline + 1;
    if (line.empty()) continue;
    for (const auto field : split(line)) {
      const std::string f(field);
      char* end = nullptr;
      std::strtod(f.c_str(), &end);
      if (f.empty() || end != f.c_str() + f.size()) return false;
    }
    return true;
  }
  return false;
}

}  // namespace

PointsCsv read_points_csv(const std::string& file, const PointColumns& columns,
                          const std::string& what) {
  const std::string text = read_text(file, kMaxKnotsFileBytes, what);
  const std::string_view body =
      std::string_view(text).substr(text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0);
  const std::string wanted = columns.names[0] + "," + columns.names[1];
  if (body.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw InputError(what + " '" + file + "' is empty (expected rows of " + wanted +
                     ", with or without the header '" + wanted + "')");
  const bool headerless = starts_with_numbers(body);
  if (headerless && columns.named)
    throw InputError(file + ":1: path.columns names the columns '" + wanted +
                     "', but the file has no header (its first line is numbers)");
  CsvRules rules;
  rules.max_rows = kMaxKnots;
  rules.rows_are = what.rfind("knots", 0) == 0 ? "knots" : "points";
  rules.no_header = headerless;
  const CsvTable table = read_csv(text, file, rules);
  // Without a header the first two columns are y and z.
  std::array<std::size_t, 2> index{0, 1};
  if (headerless && table.header.size() < 2)
    throw InputError(file + ":1: expected at least 2 values (" + wanted + ") on a line, got " +
                     std::to_string(table.header.size()));
  for (std::size_t j = 0; j < 2 && !headerless; ++j) {
    const auto it = std::find(table.header.begin(), table.header.end(), columns.names[j]);
    if (it == table.header.end())
      throw InputError(file + ":1: expected the columns '" + wanted + "' in the header, got '" +
                       joined(table.header) + "' (no column '" + columns.names[j] +
                       "'; path.columns: [Y, Z] names the columns to read)");
    index[j] = static_cast<std::size_t>(it - table.header.begin());
  }
  PointsCsv out;
  out.points.reserve(table.rows());
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const Vec2 p(table.at(r, index[0]) * columns.scale, table.at(r, index[1]) * columns.scale);
    // CAD/CAM exports repeat every segment's end as the next one's start.
    if (!out.points.empty() && out.points.back() == p) {
      ++out.repeated_dropped;
      continue;
    }
    out.points.push_back(p);
  }
  return out;
}

std::vector<Vec2> read_knots_csv(const std::string& file) {
  return read_points_csv(file, {}, "knots file").points;
}

}  // namespace twolink::io
