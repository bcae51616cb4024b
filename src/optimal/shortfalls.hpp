// Shared by the time-optimal method's profile report (profile_report.cpp) and the
// jerk-limited solve's (src/jerk/plan_jerk.cpp): the stretches where the tip stays
// more than kProfileShortfallSpeed below the profile, from samples in path order.
#pragma once

#include <twolink/optimal.hpp>

#include "optimal/path.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace twolink::detail {

class ShortfallTracker {
 public:
  /// The sample at path parameter s [m], time t [s], with the profile this far
  /// above the tip speed [m/s]; `last` closes any open stretch. Closed stretches
  /// go to `out`, with the knots (1-based) that enclose them.
  void add(double s, double t, double deficit, bool last, const std::vector<double>& knot_s,
           std::vector<ProfileShortfall>& out) {
    if (deficit > kProfileShortfallSpeed) {
      if (!open_) open_ = ProfileShortfall{s, s, t, t, 0, 0, 0.0};
      open_->s_to = s;
      open_->t_to = t;
      open_->max_deficit = std::max(open_->max_deficit, deficit);
    }
    if (open_ && (deficit <= kProfileShortfallSpeed || last)) {
      open_->knot_from = static_cast<int>(knot_interval(knot_s, open_->s_from)) + 1;
      const auto end = std::lower_bound(knot_s.begin(), knot_s.end(), open_->s_to);
      open_->knot_to = static_cast<int>(end - knot_s.begin()) + 1;
      out.push_back(*open_);
      open_.reset();
    }
  }

 private:
  std::optional<ProfileShortfall> open_;
};

}  // namespace twolink::detail
