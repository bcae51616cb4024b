#include <twolink/io/config.hpp>

#include "config_reader.hpp"

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/csv.hpp>
#include <twolink/io/limits.hpp>

#include <twolink/geometric_path.hpp>
#include <twolink/paper_example.hpp>
#include <twolink/path.hpp>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

namespace twolink::io {

using namespace detail;

namespace {

ArmParams read_arm(const Reader& r, const YAML::Node& node) {
  r.require_map(node, "arm");
  r.only_keys(node, "arm", {"l1", "l2", "lc1", "lc2", "m1", "m2", "ma", "mb", "I1", "I2", "g"});
  ArmParams arm = paper_arm();  // a configuration may leave any key at the paper's value
  const std::pair<const char*, double*> fields[] = {
      {"l1", &arm.l1}, {"l2", &arm.l2}, {"lc1", &arm.lc1}, {"lc2", &arm.lc2},
      {"m1", &arm.m1}, {"m2", &arm.m2}, {"ma", &arm.ma},   {"mb", &arm.mb},
      {"I1", &arm.I1}, {"I2", &arm.I2}, {"g", &arm.g}};
  for (const auto& [key, target] : fields)
    if (node[key]) *target = r.number(node[key], std::string("arm.") + key);
  return arm;
}

JointLimits read_limits(const Reader& r, const YAML::Node& node) {
  r.require_map(node, "limits");
  r.only_keys(node, "limits", {"velocity", "acceleration", "torque", "jerk", "position"});
  if (!node["velocity"]) r.fail(node, "limits", "needs the key 'velocity' ([VL1, VL2] rad/s)");
  if (!node["acceleration"])
    r.fail(node, "limits", "needs the key 'acceleration' ([AL1, AL2] rad/s^2)");
  JointLimits limits;
  limits.velocity = r.vec2(node["velocity"], "limits.velocity");
  limits.acceleration = r.vec2(node["acceleration"], "limits.acceleration");
  if (node["torque"]) limits.torque = r.vec2(node["torque"], "limits.torque");
  if (node["jerk"]) limits.jerk = r.vec2(node["jerk"], "limits.jerk");
  if (node["position"]) limits.position = read_position_limits(r, node["position"]);
  return limits;
}

SpeedProfile read_profile(const Reader& r, const YAML::Node& node) {
  if (!node.IsSequence()) r.fail(node, "speed_profile", "must be a list of [knot, speed] pairs");
  SpeedProfile profile;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item = "speed_profile[" + std::to_string(i) + "]";
    const auto entry = node[i];
    if (!entry.IsSequence() || entry.size() != 2)
      r.fail(entry, item, "must be a pair [knot, speed]");
    profile.breakpoints.push_back(
        {r.integer(entry[0], item + " knot"), r.number(entry[1], item + " speed")});
  }
  return profile;
}

SpeedFitOptions read_speed_fit(const Reader& r, const YAML::Node& node) {
  r.require_map(node, "speed_fit");
  r.only_keys(node, "speed_fit",
              {"iterations", "first_clamp", "clamp", "plateau", "enforce_limits"});
  SpeedFitOptions o;
  if (node["iterations"]) o.iterations = r.integer(node["iterations"], "speed_fit.iterations");
  if (node["first_clamp"]) {
    const auto v = r.numbers(node["first_clamp"], "speed_fit.first_clamp", 2);
    o.first_clamp = {v[0], v[1]};
  }
  if (node["clamp"]) {
    const auto v = r.numbers(node["clamp"], "speed_fit.clamp", 2);
    o.clamp = {v[0], v[1]};
  }
  if (node["plateau"]) o.plateau = r.number(node["plateau"], "speed_fit.plateau");
  return o;
}

// --- The task keys: geometric paths, the tip-speed cap, position limits -------

bool read_flag(const Reader& r, const YAML::Node& node, const std::string& item) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
    r.fail(node, item,
           "must be true or false, got " +
               (node.IsScalar() ? "'" + node.Scalar() + "'" : Reader::kind(node)));
  return value;
}

// Counts the documents of a YAML stream and finds the first one after the first
// that holds anything (an empty document after a final '---' is harmless).
struct DocumentScan : YAML::EventHandler {
  int documents = 0;
  YAML::Mark last;
  std::optional<YAML::Mark> second_with_content;
  void OnDocumentStart(const YAML::Mark& mark) override {
    ++documents;
    last = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { content(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    content(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    content(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    content(mark);
  }
  void OnMapEnd() override {}

 private:
  void content(const YAML::Mark& mark) {
    if (documents >= 2 && !second_with_content) second_with_content = mark;
  }
};
/// Documents a configuration may hold (one, then empty ones): bounds the scan.
constexpr int kMaxDocuments = 64;

void read_tf(const Reader& r, const YAML::Node& node, PaperOptions& paper) {
  if (node.IsScalar() && node.Scalar() == "auto")
    paper.tf.reset();
  else
    paper.tf = r.number(node, "tf");
}

}  // namespace

// Sets root[k1][k2]...[kn] = VALUE for one "KEY=VALUE" override.
void detail::apply_override(YAML::Node& root, const std::string& assignment) {
  const auto fail = [&](const std::string& why) {
    throw InputError("--set '" + assignment + "': " + why);
  };
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) fail("must be KEY=VALUE, e.g. arm.mb=2.5");
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    fail("the value is not YAML: " + e.msg);
  }
  if (!value.IsDefined() || value.IsNull()) fail("the value is empty");
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // yaml-cpp nodes are references and `=` assigns through them: walk with reset().
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].empty()) fail("the key '" + key + "' has an empty part");
    if (i + 1 == parts.size()) {
      node[parts[i]] = value;
      break;
    }
    const YAML::Node next = node[parts[i]];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap())
      fail("'" + parts[i] + "' in '" + key + "' is not a mapping");
    if (!next.IsDefined() || next.IsNull()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    const YAML::Node child = node[parts[i]];
    node.reset(child);
  }
}

Config parse_config(const std::string& text, const std::string& source, const std::string& base_dir,
                    const Overrides& overrides) {
  // A UTF-8 byte order mark before the first key is no part of the YAML.
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  const std::string_view body =
      std::string_view(text).substr(text.rfind(kBom, 0) == 0 ? kBom.size() : 0);
  YAML::Node root;
  DocumentScan scan;
  try {
    root = YAML::Load(std::string(body));
    // yaml-cpp 0.7's LoadAll never returns on a ',' outside [...] or {...}: it
    // yields empty documents without end, growing memory. So the root is loaded
    // alone and the documents are counted by events, a bounded number of them.
    std::istringstream in{std::string(body)};
    YAML::Parser parser(in);
    while (scan.documents <= kMaxDocuments && parser.HandleNextDocument(scan)) {
    }
  } catch (const YAML::ParserException& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  const Reader r(source);
  if (scan.documents > kMaxDocuments)
    throw InputError(source + ":" + std::to_string(scan.last.line + 1) +
                     ": malformed YAML: more than " + std::to_string(kMaxDocuments) +
                     " documents (a ',' outside [...] or {...}?)");
  // A second document (after `---`) would be silently ignored: it is an error.
  if (scan.second_with_content)
    throw InputError(source + ":" + std::to_string(scan.second_with_content->line + 1) +
                     ": the configuration must be one YAML document, but a second one starts here "
                     "(after '---')");
  if (!root.IsMap()) r.fail(root, "the configuration", "must be a mapping of keys to values");
  for (const auto& assignment : overrides) apply_override(root, assignment);
  r.only_keys(root, "",
              {"method", "arm", "elbow", "path", "tf", "limits", "linear_scaling", "speed_profile",
               "speed_fit", "output", "speed_limit", "joints", "ros"});
  Config c;
  auto& p = c.problem;
  auto& paper = c.method.paper;
  // tf absent or `auto`: the initial spline is scaled to meet the binding limit.
  if (const auto method = root["method"]) {
    const auto m = r.text(method, "method");
    if (const auto parsed = method_from_string(m))
      c.method.method = *parsed;
    else
      r.fail(method, "method", "must be 'paper' or 'optimal', got '" + m + "'");
  }
  p.arm = root["arm"] ? read_arm(r, root["arm"]) : paper_arm();
  if (const auto elbow = root["elbow"]) {
    const auto e = r.text(elbow, "elbow");
    if (e == "positive")
      p.elbow = Elbow::positive;
    else if (e == "negative")
      p.elbow = Elbow::negative;
    else if (e == "auto")
      p.elbow = Elbow::automatic;
    else
      r.fail(elbow, "elbow", "must be 'positive' or 'negative' (or 'auto'), got '" + e + "'");
  }
  if (!root["path"]) r.fail(root, "the configuration", "needs the key 'path'");
  p.knots = read_path(r, root["path"], base_dir);
  read_path_geometry(r, root["path"], p);
  if (root["tf"]) read_tf(r, root["tf"], paper);
  if (const auto cap = root["speed_limit"]) p.speed_limit = r.number(cap, "speed_limit");
  if (!root["limits"]) r.fail(root, "the configuration", "needs the key 'limits'");
  p.limits = read_limits(r, root["limits"]);
  if (const auto ls = root["linear_scaling"]) {
    const auto v = r.text(ls, "linear_scaling");
    if (v == "paper")
      paper.linear_scaling = LinearScalingVariant::paper;
    else if (v == "tight")
      paper.linear_scaling = LinearScalingVariant::tight;
    else
      r.fail(ls, "linear_scaling", "must be 'tight' or 'paper', got '" + v + "'");
  }
  if (const auto sp = root["speed_profile"]; sp && sp.IsMap())
    p.arc_length_profile = read_arc_length_profile(r, sp);
  else if (sp && !sp.IsNull())
    p.profile = read_profile(r, sp);
  if (root["joints"]) read_joints(r, root["joints"], c);
  if (root["ros"]) c.ros = read_ros(r, root["ros"]);
  if (root["speed_fit"]) paper.speed_fit = read_speed_fit(r, root["speed_fit"]);
  if (const auto sf = root["speed_fit"]; sf && sf["enforce_limits"])
    paper.enforce_limits = read_flag(r, sf["enforce_limits"], "speed_fit.enforce_limits");
  if (const auto out = root["output"]) {
    r.require_map(out, "output");
    r.only_keys(out, "output", {"rate"});
    if (out["rate"]) c.output.rate = r.number(out["rate"], "output.rate");
  }
  // Numbers are checked here too, so a bad value is reported before any work.
  validate(p);
  validate(c.method.paper);
  if (p.profile) validate_fit_size(c.method.paper.speed_fit, p.knots.size());
  validate(c.method.optimal);
  if (!(c.output.rate > 0.0) || !std::isfinite(c.output.rate))
    throw InputError(fmt::format("output.rate must be positive and finite, got {}", c.output.rate));
  return c;
}

Config load_config_file(const std::string& file, const Overrides& overrides) {
  if (file == "-") {
    // Standard input, bounded as a file is: one byte past the bound is enough to
    // tell that it is too long.
    std::string text;
    char buffer[65536];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, stdin)) > 0) {
      text.append(buffer, got);
      if (text.size() > kMaxConfigBytes)
        throw InputError("the configuration on standard input is larger than " +
                         std::to_string(kMaxConfigBytes) + " bytes");
    }
    return parse_config(text, "<stdin>", ".", overrides);
  }
  const std::string text = read_text(file, kMaxConfigBytes, "config file");
  const auto dir = std::filesystem::path(file).parent_path();
  return parse_config(text, file, dir.empty() ? "." : dir.string(), overrides);
}

}  // namespace twolink::io
