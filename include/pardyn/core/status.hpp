#pragma once
// Result codes of every pardyn kernel. Kernels never throw; they return one of these.

namespace pardyn {

enum class Status : int {
  Ok = 0,
  Unreachable = -1,        // the requested pose / joint set has no real solution
  Singular = -2,           // a Jacobian factor is below the caller's threshold
  NonFiniteInput = -3,     // NaN or infinity among the inputs, or finite inputs whose result overflows
  InvalidParameters = -4,  // geometry or inertia that describes no robot
  NotConverged = -5,       // an iterative solve hit its iteration cap
};

constexpr bool ok(Status s) noexcept { return s == Status::Ok; }

// Static strings only: safe on the real-time path and in firmware.
constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::Unreachable: return "unreachable";
    case Status::Singular: return "singular";
    case Status::NonFiniteInput: return "non-finite input";
    case Status::InvalidParameters: return "invalid parameters";
    case Status::NotConverged: return "not converged";
  }
  return "unknown status";
}

}  // namespace pardyn
