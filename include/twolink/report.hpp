// What a method reports beyond the motion, as data: every writer (summary.json,
// plan.json, the CLI report, extra CSV files) shows it without knowing which
// method made it.
#pragma once

#include <twolink/spline.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace twolink {

/// A JSON-like value: null, a flag, an integer, a number, a text, a list or an
/// ordered mapping.
class ReportValue {
 public:
  using Array = std::vector<ReportValue>;
  using Object = std::vector<std::pair<std::string, ReportValue>>;
  using Variant =
      std::variant<std::monostate, bool, std::int64_t, double, std::string, Array, Object>;

  ReportValue() = default;  // null
  ReportValue(bool v) : value(v) {}
  ReportValue(int v) : value(std::int64_t{v}) {}
  ReportValue(std::int64_t v) : value(v) {}
  ReportValue(std::size_t v) : value(static_cast<std::int64_t>(v)) {}
  ReportValue(double v) : value(v) {}
  ReportValue(const char* v) : value(std::string(v)) {}
  ReportValue(std::string v) : value(std::move(v)) {}
  ReportValue(Array v) : value(std::move(v)) {}
  ReportValue(Object v) : value(std::move(v)) {}
  /// A list of numbers.
  static ReportValue numbers(const std::vector<double>& v) {
    return ReportValue(Array(v.begin(), v.end()));
  }

  /// The value at `key` of a mapping; nullptr when absent or not a mapping.
  const ReportValue* find(std::string_view key) const {
    if (const auto* o = std::get_if<Object>(&value))
      for (const auto& [k, v] : *o)
        if (k == key) return &v;
    return nullptr;
  }
  /// A number's (or an integer's) value; NaN for anything else.
  double number() const {
    if (const auto* d = std::get_if<double>(&value)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
    return std::numeric_limits<double>::quiet_NaN();
  }

  Variant value;
};

/// The value at `key` of a report's mapping; nullptr when absent.
inline const ReportValue* find(const ReportValue::Object& object, std::string_view key) {
  for (const auto& [k, v] : object)
    if (k == key) return &v;
  return nullptr;
}

/// One more CSV file of the plan folder: a header line and rows of numbers
/// (each written in the shortest form that reads back exactly).
struct ReportTable {
  std::string file;    // e.g. "iterations.csv"
  std::string header;  // column names, comma-separated
  std::vector<std::vector<double>> rows;
};

struct MethodReport {
  ReportValue::Object summary;      // more keys of summary.json
  ReportValue::Object final;        // more keys of summary.json's "final"
  ReportValue::Object figures;      // more keys of plan.json (what the figures read)
  std::vector<std::string> lines;   // the CLI report's lines about the method's own stages
  std::vector<ReportTable> tables;  // more CSV files of the plan folder
  /// phi_j of the joint path the method planned before it retimed the motion,
  /// where the retiming moved the tip between knots (the paper's initial
  /// splines, in their own parameter); empty: the motion's own path.
  std::array<CubicSpline, 2> planned_path;
};

}  // namespace twolink
