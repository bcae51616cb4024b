// The limit checks every method reports: ratios of the continuous maxima to the
// limits, and the message of a plan that exceeds one.
#pragma once

#include <twolink/limits.hpp>
#include <twolink/problem.hpp>
#include <twolink/result.hpp>

#include <optional>
#include <string>

namespace twolink::detail {

/// The ratios; a limit holds within `tolerance` (relative). Torque and jerk are
/// checked where both the limit and the maximum are given.
LimitChecks check_limits(const Maxima& maxima, const JointLimits& limits, double tolerance);

/// "joint 1 acceleration 0.8 rad/s^2 is 200 % of its limit 0.4 rad/s^2; ..." for
/// every limit that does not hold; empty when all do.
std::string exceeded_limits(const LimitChecks& checks, const Maxima& maxima,
                            const JointLimits& limits);

/// Sets result.maxima.torque / jerk (with those limits; a method may have set a
/// tighter bound already), result.checks and result.status (ok or
/// limits_exceeded) from the maxima.
void finish_limit_checks(Result& result, double tolerance);

/// Every method starts and ends at rest: where holding the arm still at knot
/// `knot` (angles `phi`) needs more torque than limits.torque gives, no motion
/// exists. The message names the joint, the limit, the knot, the tip and the
/// gravity torque; nullopt where the limits suffice or there are none.
std::optional<std::string> gravity_at_rest_excess(const Problem& problem, const Vec2& phi,
                                                  std::size_t knot);

}  // namespace twolink::detail
