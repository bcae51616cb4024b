// The YAML configuration of `twolink plan`: every key of PlanInput plus output
// options. Strict: unknown keys, wrong types and wrong vector sizes are errors
// that name the key (and the line).
#pragma once

#include <twolink/plan.hpp>

#include <string>

namespace twolink::io {

struct OutputOptions {
  double rate = 100.0;  // [Hz] sampling rate of trajectory.csv
};

/// Which planner runs the configuration.
enum class Method {
  paper,    // the paper's two phases: linear scaling, then the speed fit (default)
  optimal,  // time-optimal along the fixed path (include/twolink/optimal.hpp)
};

struct Config {
  Method method = Method::paper;
  PlanInput plan;
  OutputOptions output;
};

/// Parses a configuration file. Relative `path.knots_file` entries are resolved
/// against the file's folder. Throws InputError.
Config load_config_file(const std::string& file);

/// Parses configuration text; `source` names it in messages, `base_dir` resolves
/// relative knot files. Throws InputError.
Config parse_config(const std::string& text, const std::string& source,
                    const std::string& base_dir = ".");

}  // namespace twolink::io
