#pragma once
/// @file status.hpp
/// Error reporting without exceptions: fallible operations return `Result<T>`.
///
/// The core never throws (flight software builds with -fno-exceptions). A failed result carries a
/// `Status` code and a static, human-readable message that names the offending parameter and the
/// rule it broke, e.g. "n: mean motion must be finite and > 0". The Python layer raises
/// `ValueError` with exactly that message.

namespace cw {

/// Why an operation failed. `kOk` means it did not.
enum class Status {
  kOk = 0,
  kInvalidArgument,       ///< an input is outside its documented domain
  kSingularInPlane,       ///< the in-plane 2x2 block Phi_rv is (numerically) singular
  kSingularOutOfPlane,    ///< sin(n t) = 0: the out-of-plane block Phi_rv is singular
  kUnreachable,           ///< the constrained problem has no solution (e.g. radial target without radial impulse)
  kIntegratorFailure,     ///< the numerical reference integrator did not reach the requested time
  kUnavailable,           ///< the feature was not compiled in
  kCancelled,             ///< stopped early by a cw::Cancellation (cw/parallel.hpp); outputs are incomplete
};

/// A value, or the reason it could not be computed. `value` is value-initialised on failure.
template <typename T>
struct Result {
  T value{};
  Status status = Status::kOk;
  const char* message = "";

  [[nodiscard]] constexpr bool ok() const noexcept { return status == Status::kOk; }
  constexpr explicit operator bool() const noexcept { return ok(); }

  static Result success(const T& v) noexcept { return Result{v, Status::kOk, ""}; }
  static Result failure(Status s, const char* why) noexcept { return Result{T{}, s, why}; }
};

/// A status with its message, for operations that produce no value.
struct Error {
  Status status = Status::kOk;
  const char* message = "";
  [[nodiscard]] constexpr bool ok() const noexcept { return status == Status::kOk; }
};

}  // namespace cw
