#include <twolink/status.hpp>

namespace twolink {

std::string_view to_string(StatusCode code) {
  switch (code) {
    case StatusCode::ok: return "ok";
    case StatusCode::invalid_input: return "invalid_input";
    case StatusCode::limits_exceeded: return "limits_exceeded";
    case StatusCode::infeasible: return "infeasible";
    case StatusCode::not_converged: return "not_converged";
    case StatusCode::cancelled: return "cancelled";
  }
  return "unknown";
}

}  // namespace twolink
