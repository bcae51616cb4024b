#include <twolink/io/config.hpp>

#include "config_reader.hpp"

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/csv.hpp>
#include <twolink/io/limits.hpp>

#include <twolink/geometric_path.hpp>
#include <twolink/paper_arm.hpp>
#include <twolink/path.hpp>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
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

// `arm.mb: [lightest, heaviest]` is a payload range; arm.mb is then its heaviest end.
ArmParams read_arm(const Reader& r, const YAML::Node& node, std::optional<PayloadRange>& range) {
  r.require_map(node, "arm");
  r.only_keys(node, "arm", {"l1", "l2", "lc1", "lc2", "m1", "m2", "ma", "mb", "I1", "I2", "g"});
  ArmParams arm = paper_arm();  // a configuration may leave any key at the paper's value
  const std::pair<const char*, double*> fields[] = {
      {"l1", &arm.l1}, {"l2", &arm.l2}, {"lc1", &arm.lc1}, {"lc2", &arm.lc2},
      {"m1", &arm.m1}, {"m2", &arm.m2}, {"ma", &arm.ma},   {"mb", &arm.mb},
      {"I1", &arm.I1}, {"I2", &arm.I2}, {"g", &arm.g}};
  for (const auto& [key, target] : fields) {
    if (!node[key]) continue;
    if (target == &arm.mb && node[key].IsSequence()) {
      const auto ends = r.numbers(node[key], "arm.mb", 2);
      range = PayloadRange{ends[0], ends[1]};
      arm.mb = ends[1];
      continue;
    }
    *target = r.number(node[key], std::string("arm.") + key);
  }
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

// --- The task keys: geometric paths, the tip-speed cap, position limits -------

bool read_flag(const Reader& r, const YAML::Node& node, const std::string& item) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
    r.fail(node, item,
           "must be true or false, got " +
               (node.IsScalar() ? "'" + node.Scalar() + "'" : Reader::kind(node)));
  return value;
}

// The configuration's root as a method's option reader sees it: dotted keys,
// and every message naming the source and the line.
class YamlOptionReader final : public OptionReader {
 public:
  YamlOptionReader(const Reader& r, const YAML::Node& root) : r_(r), root_(root) {}

  bool has(std::string_view key) const override {
    const YAML::Node n = find(key);
    return n.IsDefined() && !n.IsNull();
  }
  bool is_word(std::string_view key, std::string_view word) const override {
    const YAML::Node n = find(key);
    return n.IsScalar() && n.Tag() != "!" && n.Scalar() == word;
  }
  double number(std::string_view key) const override { return r_.number(find(key), name(key)); }
  int integer(std::string_view key) const override { return r_.integer(find(key), name(key)); }
  bool flag(std::string_view key) const override { return read_flag(r_, find(key), name(key)); }
  std::string text(std::string_view key) const override { return r_.text(find(key), name(key)); }
  std::vector<double> numbers(std::string_view key, std::size_t count) const override {
    return r_.numbers(find(key), name(key), count);
  }
  void only_keys(std::string_view key, const std::vector<std::string>& allowed) const override {
    const YAML::Node n = find(key);
    r_.require_map(n, name(key));
    r_.only_keys(n, name(key), {allowed.begin(), allowed.end()});
  }
  [[noreturn]] void fail(std::string_view key, const std::string& what) const override {
    r_.fail(find(key), name(key), what);
  }

 private:
  static std::string name(std::string_view key) { return std::string(key); }
  // The node at a dotted key (undefined where a part is missing).
  YAML::Node find(std::string_view key) const {
    YAML::Node node;
    node.reset(root_);
    for (std::size_t start = 0;;) {
      const auto dot = key.find('.', start);
      const std::string part(key.substr(start, dot == std::string_view::npos ? dot : dot - start));
      if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
      const YAML::Node next = node[part];
      if (!next.IsDefined()) return next;
      node.reset(next);
      if (dot == std::string_view::npos) return node;
      start = dot + 1;
    }
  }

  const Reader& r_;
  YAML::Node root_;
};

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

// The documents of `text`, counted by events, a bounded number of them: yaml-cpp
// 0.7's LoadAll never returns on a ',' outside [...] or {...} (it yields empty
// documents without end, growing memory). Throws YAML::ParserException.
DocumentScan scan_documents(const std::string& text) {
  DocumentScan scan;
  std::istringstream in{text};
  YAML::Parser parser(in);
  while (scan.documents <= kMaxDocuments && parser.HandleNextDocument(scan)) {
  }
  return scan;
}

// `text` with its control characters written as escapes (\n, \x01): a message
// stays one line whatever the user typed.
std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\x{:02x}", u);
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

// Sets root[k1][k2]...[kn] = VALUE for one "KEY=VALUE" override.
void detail::apply_override(YAML::Node& root, const std::string& assignment) {
  const auto fail = [&](const std::string& why) {
    throw InputError("--set '" + printable(assignment) + "': " + why);
  };
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) fail("must be KEY=VALUE, e.g. arm.mb=2.5");
  const std::string key = assignment.substr(0, eq);
  const auto control = std::find_if(key.begin(), key.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
  if (control != key.end())
    fail("the key '" + printable(key) + "' holds a control character (" +
         printable(std::string(1, *control)) + ")");
  YAML::Node value;
  DocumentScan scan;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
    scan = scan_documents(assignment.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    fail("the value is not YAML: " + e.msg);
  }
  // YAML::Load keeps the first document: a second one would be dropped in silence.
  if (scan.second_with_content || scan.documents > kMaxDocuments)
    fail("the value must be one YAML document, but a second one starts after '---'");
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

void detail::read_speed_keys(const Reader& r, const YAML::Node& node, Problem& p) {
  if (const auto cap = node["speed_limit"]) p.speed_limit = r.number(cap, "speed_limit");
  if (const auto sp = node["speed_profile"]; sp && sp.IsMap()) {
    p.arc_length_profile = read_arc_length_profile(r, sp);
    p.profile.reset();
  } else if (sp && !sp.IsNull()) {
    p.profile = read_profile(r, sp);
    p.arc_length_profile.reset();
  }
}

Config parse_config(const std::string& text, const std::string& source, const std::string& base_dir,
                    const Overrides& overrides) {
  // A UTF-8 byte order mark before the first key is no part of the YAML.
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  const std::string_view body =
      std::string_view(text).substr(text.rfind(kBom, 0) == 0 ? kBom.size() : 0);
  // Text from Python or a pipe has the bound a config file has.
  if (text.size() > kMaxConfigBytes)
    throw InputError(fmt::format("{} is {} bytes, more than the {} bytes ({} MiB) twolink reads "
                                 "from a configuration",
                                 source, text.size(), kMaxConfigBytes, kMaxConfigBytes / kMiB));
  YAML::Node root;
  DocumentScan scan;
  try {
    // The root is loaded alone, the documents counted apart (scan_documents).
    root = YAML::Load(std::string(body));
    scan = scan_documents(std::string(body));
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
  // The task's keys, and every registered method's option keys.
  std::set<std::string> keys{"method",        "arm",         "elbow",       "path",   "limits",
                             "speed_profile", "output",      "speed_limit", "joints", "ros",
                             "moves",         "start_state", "cell"};
  std::string method_names;
  for (const Method& m : registered_methods()) {
    for (const auto& k : method_entry(m).option_keys) keys.insert(k);
    method_names += (method_names.empty() ? "'" : ", '") + m.name() + "'";
  }
  r.only_keys(root, "", keys);
  Config c;
  auto& p = c.problem;
  // Without `method:` a configuration plans time-optimally: the paper's method is
  // the choice a file makes by name (the files that reproduce the paper do).
  c.method.method = Method::optimal;
  if (const auto method = root["method"]) {
    const auto m = r.text(method, "method");
    if (const auto parsed = method_from_string(m))
      c.method.method = *parsed;
    else
      r.fail(method, "method", "must be one of " + method_names + ", got '" + m + "'");
  }
  p.arm = root["arm"] ? read_arm(r, root["arm"], p.payload_range) : paper_arm();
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
  const bool program = static_cast<bool>(root["moves"]);
  if (program && root["path"])
    r.fail(root["path"], "path",
           "and 'moves' exclude each other: give the path of each move under moves");
  if (program && root["start_state"])
    r.fail(root["start_state"], "start_state", "is for a single path: the moves start at rest");
  if (!program) {
    if (!root["path"]) r.fail(root, "the configuration", "needs the key 'path' (or 'moves')");
    p.knots = read_path(r, root["path"], base_dir, &c.path_notes);
    read_path_geometry(r, root["path"], p);
    if (const auto state = root["start_state"]) read_start_state(r, state, p);
  }
  if (!root["limits"]) r.fail(root, "the configuration", "needs the key 'limits'");
  p.limits = read_limits(r, root["limits"]);
  read_speed_keys(r, root, p);
  if (const auto cell = root["cell"]) p.cell = read_cell(r, cell);  // before the moves copy p
  if (program) {
    c.program = read_program(r, root["moves"], base_dir, p);
    p = c.program.moves.front().problem;
  }
  if (root["joints"]) read_joints(r, root["joints"], c);
  if (root["ros"]) c.ros = read_ros(r, root["ros"]);
  // Every method's options: a configuration may carry options for any of them.
  const YamlOptionReader options(r, root);
  for (const Method& m : registered_methods()) method_entry(m).read_options(options, c.method);
  if (const auto out = root["output"]) {
    r.require_map(out, "output");
    r.only_keys(out, "output", {"rate"});
    if (out["rate"]) c.output.rate = r.number(out["rate"], "output.rate");
  }
  // Numbers are checked here too, so a bad value is reported before any work.
  for (const Move& m : c.program.moves) {
    validate(m.problem);
    if (m.problem.profile) validate_fit_size(c.method.paper.speed_fit, m.problem.knots.size());
  }
  if (program) validate(c.program);
  validate(p);
  for (const Method& m : registered_methods()) method_entry(m).validate_options(c.method);
  if (p.profile) validate_fit_size(c.method.paper.speed_fit, p.knots.size());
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
