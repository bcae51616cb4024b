// Expected outcomes of planning valid input, as fixed codes with names: a
// controller can plan without exceptions (Planner::plan) and branch on the code.
// Invalid input is a different thing: InputError (or Status::invalid_input from
// the non-throwing entry point).
#pragma once

#include <string>
#include <string_view>

namespace twolink {

enum class StatusCode : int {
  ok = 0,               // a plan within every limit
  invalid_input = 1,    // the input is wrong (only from Planner::plan; plan() throws)
  limits_exceeded = 2,  // a plan exists, but a limit is exceeded (the message says which)
  infeasible = 3,       // valid input, but the limits admit no motion (nothing planned)
  not_converged = 4,    // the numerical solve stopped short of its tolerance (the message says
                        // why); the plan is its last iterate, checked like any other
  cancelled = 5,        // MethodOptions::stop_requested returned true: nothing planned
};

/// "ok", "invalid_input", "limits_exceeded", "infeasible", "not_converged", "cancelled".
std::string_view to_string(StatusCode code);

struct Status {
  StatusCode code = StatusCode::ok;
  std::string message;  // what happened, naming the limit, place and value; empty when ok

  bool ok() const { return code == StatusCode::ok; }
  std::string_view name() const { return to_string(code); }
};

}  // namespace twolink
