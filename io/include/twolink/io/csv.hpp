// CSV input: one strict reader of numeric tables, and the knots file on top of it.
#pragma once

#include <twolink/types.hpp>

#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace twolink::io {

/// A numeric table: a header of column names and rows of finite numbers, stored
/// row after row.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<double> values;  // row r, column c at r * header.size() + c

  std::size_t rows() const { return header.empty() ? 0 : values.size() / header.size(); }
  double at(std::size_t row, std::size_t column) const {
    return values[row * header.size() + column];
  }
};

/// What a table must look like.
struct CsvRules {
  std::vector<std::string> header;  // the exact header; empty: any non-empty names
  std::size_t max_rows = std::numeric_limits<std::size_t>::max();
  std::string rows_are = "rows";  // what a row is, for the message on too many
  bool empty_is_nan = false;      // an empty field means "no value" (read as NaN)
  /// The first line is a row too; the columns are named "column 1", "column 2", ...
  bool no_header = false;
};

/// Parses `text`: the first non-blank line is the header, every further non-blank
/// line a row of as many finite numbers. A UTF-8 byte order mark at the start and
/// CRLF line ends are accepted; blanks around fields are ignored. Throws
/// InputError naming `source`, the line and the column on anything malformed, on
/// a header other than `rules.header`, and on more than `rules.max_rows` rows.
CsvTable read_csv(std::string_view text, const std::string& source, const CsvRules& rules = {});

/// A table by column name, for files whose columns have names (the plan folder's).
struct CsvColumns {
  std::string file;                          // as given, for messages
  std::vector<std::string> header;           // the column names
  std::vector<std::vector<double>> columns;  // one vector per column, NaN for empty fields

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  /// The column named `name`; throws InputError naming the file when it has none.
  const std::vector<double>& col(std::string_view name) const;
};

/// read_csv with the exact `header` (comma-separated names), empty fields as NaN.
CsvColumns parse_csv_columns(const std::string& text, const std::string& file,
                             std::string_view header);
/// The same on the file's content (read_text, bounded). Throws InputError.
CsvColumns read_csv_columns(const std::filesystem::path& file, std::string_view header);

/// Which columns of a points file hold y and z, and in what unit.
struct PointColumns {
  std::array<std::string, 2> names{"y", "z"};  // header names of y and z
  bool named = false;  // the names were given (`path.columns`): the file needs a header
  double scale = 1.0;  // [m] per unit of the file: 1e-3 for `path.unit: mm`
};

/// The points of a CSV file and how many consecutive repeats were dropped.
struct PointsCsv {
  std::vector<Vec2> points;  // [m]
  std::size_t repeated_dropped = 0;
};

/// Points (y, z) from a CSV file, one per line: with a header, the columns named
/// by `columns.names` (other columns are ignored); without one (a first line of
/// numbers), the first two columns. A point equal to the one before is dropped
/// and counted. At most kMaxKnots rows in a file of at most kMaxKnotsFileBytes
/// (io/limits.hpp). `what` names the file in messages ("knots file"). Throws
/// InputError naming the file and line on anything malformed or unreadable.
PointsCsv read_points_csv(const std::string& file, const PointColumns& columns = {},
                          const std::string& what = "points file");

/// read_points_csv with the columns y and z in metres: the knots alone.
std::vector<Vec2> read_knots_csv(const std::string& file);

}  // namespace twolink::io
