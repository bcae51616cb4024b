#include <twolink/options.hpp>

#include "check.hpp"

#include <cmath>
#include <string>

namespace twolink {

void validate(const PaperOptions& options) {
  // A tf so small or so large that the knot intervals underflow or overflow
  // would otherwise surface as a spline message that does not name tf.
  if (options.tf) {
    detail::require_positive("tf", *options.tf);
    detail::require_in_range("tf", *options.tf, kMinTf, kMaxTf, "s");
  }
  validate(options.speed_fit);
}

void validate(const OptimalOptions& options) {
  if (options.min_stages < 1)
    throw InputError("optimal.min_stages must be at least 1, got " +
                     std::to_string(options.min_stages));
  if (options.refine_factor < 1)
    throw InputError("optimal.refine_factor must be at least 1, got " +
                     std::to_string(options.refine_factor));
  if (options.min_stages > kMaxOptimalStages)
    throw InputError("optimal.min_stages must be at most " + std::to_string(kMaxOptimalStages) +
                     ", got " + std::to_string(options.min_stages));
  if (static_cast<double>(options.min_stages) * options.refine_factor > kMaxRefinedStages)
    throw InputError(
        "optimal.min_stages x optimal.refine_factor = " + std::to_string(options.min_stages) +
        " x " + std::to_string(options.refine_factor) + " must be at most " +
        detail::num(kMaxRefinedStages) + " (the finest grid a refinement may build)");
  if (options.max_refinements < 0)
    throw InputError("optimal.max_refinements must be non-negative, got " +
                     std::to_string(options.max_refinements));
  if (!(options.jerk.time_limit > 0.0) || !std::isfinite(options.jerk.time_limit))
    throw InputError("optimal.jerk.time_limit must be a positive, finite time in seconds, got " +
                     detail::num(options.jerk.time_limit) + " s");
}

}  // namespace twolink
