// Expected outcomes of a method that plans nothing, thrown inside the library and
// turned into the Result's status by the method's entry point (every method
// uses them: they belong to none).
#pragma once

#include <string>

namespace twolink::detail {

// Valid input whose limits admit no motion: the plan's status, not an InputError.
struct Infeasible {
  std::string message;
};

// A numerical solve that returned no usable law: StatusCode::not_converged,
// nothing planned.
struct NotConverged {
  std::string message;
};

}  // namespace twolink::detail
