// A joined result's report, method by method: each part's own report (the
// method's functions read their own details only), gathered. And the limit a
// result comes nearest to, for a program's move records.
#include "program/joined.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <type_traits>

namespace twolink::detail {

namespace {

using Object = ReportValue::Object;

bool same(const ReportValue& a, const ReportValue& b);

bool same_object(const Object& a, const Object& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].first != b[i].first || !same(a[i].second, b[i].second)) return false;
  return true;
}

bool same(const ReportValue& a, const ReportValue& b) {
  if (a.value.index() != b.value.index()) return false;
  if (const auto* x = std::get_if<ReportValue::Array>(&a.value)) {
    const auto& y = std::get<ReportValue::Array>(b.value);
    return x->size() == y.size() && std::equal(x->begin(), x->end(), y.begin(), same);
  }
  if (const auto* x = std::get_if<Object>(&a.value))
    return same_object(*x, std::get<Object>(b.value));
  return std::visit(
      [&b](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, ReportValue::Array> || std::is_same_v<T, Object>)
          return false;  // handled above
        else
          return x == std::get<T>(b.value);
      },
      a.value);
}

// Each key of the first part's mapping, its value the list of every part's
// (null where no part has one: a stage the method does not have).
Object per_part(const std::vector<const Object*>& parts) {
  Object out;
  for (const auto& [key, unused] : *parts.front()) {
    ReportValue::Array values;
    bool any = false;
    for (const Object* p : parts) {
      const ReportValue* v = find(*p, key);
      values.push_back(v ? *v : ReportValue{});
      any = any || !std::holds_alternative<std::monostate>(values.back().value);
    }
    out.emplace_back(key, any ? ReportValue(std::move(values)) : ReportValue{});
  }
  return out;
}

// Each key of the first part's mapping where every part agrees; null elsewhere
// (a stage of one part is not the whole's).
Object agreed(const std::vector<const Object*>& parts) {
  Object out;
  for (const auto& [key, value] : *parts.front()) {
    bool all = true;
    for (const Object* p : parts) {
      const ReportValue* v = find(*p, key);
      all = all && v != nullptr && same(*v, value);
    }
    out.emplace_back(key, all ? value : ReportValue{});
  }
  return out;
}

std::string seconds(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4f", t);
  return buffer;
}

MethodReport joined_report(const Result& r, const JoinedDetails& d, double rate) {
  std::vector<MethodReport> reports;
  for (const Result& part : d.parts)
    reports.push_back(method_entry(part.method).report(part, rate));
  std::vector<const Object*> summaries, finals, figures;
  for (const auto& rep : reports) {
    summaries.push_back(&rep.summary);
    finals.push_back(&rep.final);
    figures.push_back(&rep.figures);
  }
  MethodReport out;
  out.summary = per_part(summaries);
  out.final = per_part(finals);
  out.figures = agreed(figures);
  const std::size_t n = d.parts.size();
  out.lines.push_back("twolink plan (" + r.method.name() + "): " + std::to_string(n) +
                      " parts planned from rest to rest, joined at rest");
  for (std::size_t k = 0; k < n; ++k) {
    out.lines.push_back("  part " + std::to_string(k + 1) + " of " + std::to_string(n) + ", t " +
                        seconds(d.t_start[k]) + " to " +
                        seconds(d.t_start[k] + d.parts[k].duration) + " s:");
    for (const auto& line : reports[k].lines) out.lines.push_back("    " + line);
  }
  return out;
}

}  // namespace

MethodEntry with_joined_parts(MethodEntry entry) {
  entry.report = [own = entry.report](const Result& r, double rate) {
    if (const auto* d = r.details_as<JoinedDetails>()) return joined_report(r, *d, rate);
    return own(r, rate);
  };
  entry.profile_speed = [own = entry.profile_speed](const Result& r, double t) {
    const auto* d = r.details_as<JoinedDetails>();
    if (d == nullptr) return own(r, t);
    std::size_t k = 0;
    while (k + 1 < d->parts.size() && t >= d->t_start[k + 1]) ++k;
    const Result& part = d->parts[k];
    return method_entry(part.method)
        .profile_speed(part, std::clamp(t - d->t_start[k], 0.0, part.duration));
  };
  return entry;
}

std::string binding_limit(const Result& r) {
  const LimitChecks& c = r.checks;
  std::string name;
  double top = -1.0;
  const auto consider = [&](LimitKind kind, const Vec2& ratio) {
    for (int j = 0; j < 2; ++j)
      if (ratio[j] > top) {
        top = ratio[j];
        name = std::string(config_key(kind)) + "[" + std::to_string(j) + "]";
      }
  };
  consider(LimitKind::velocity, c.velocity_ratio);
  consider(LimitKind::acceleration, c.acceleration_ratio);
  if (c.torque_ratio) consider(LimitKind::torque, *c.torque_ratio);
  if (c.jerk_ratio) consider(LimitKind::jerk, *c.jerk_ratio);
  if (c.tip_speed_ratio && *c.tip_speed_ratio > top)
    name = std::string(config_key(LimitKind::speed_limit));
  return name;
}

}  // namespace twolink::detail
