// Shared types, status codes and validation helpers.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace unicycle {

template <class Scalar> using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
template <class Scalar> using Vector4 = Eigen::Matrix<Scalar, 4, 1>;
template <class Scalar> using Matrix2 = Eigen::Matrix<Scalar, 2, 2>;
template <class Scalar> using Matrix4 = Eigen::Matrix<Scalar, 4, 4>;

/// Outcome of a per-step call. Per-step paths never throw; they report here.
enum class Status : int {
  kOk = 0,
  /// ‖u‖ fell below the tracker's threshold: the desired heading is undefined there,
  /// so the output is the finite fallback documented in GeometricTracker.
  kDegenerateReference = 1,
  /// A measurement, reference or estimate was NaN or infinite; the command is zero and
  /// no state was changed.
  kNonFiniteInput = 2,
  /// A measured heading was not a rotation (‖(cos, sin)‖ off 1 by more than the tolerance);
  /// the command is zero and no state was changed.
  kInvalidHeading = 3,
  /// The reference is at rest and the robot within the stop tolerance: the desired heading is
  /// held and the robot only drives along its heading (see Controller).
  kStopped = 4,
};

inline const char* toString(Status status) noexcept {
  switch (status) {
    case Status::kOk: return "ok";
    case Status::kDegenerateReference: return "degenerate_reference";
    case Status::kNonFiniteInput: return "non_finite_input";
    case Status::kInvalidHeading: return "invalid_heading";
    case Status::kStopped: return "stopped";
  }
  return "unknown";
}

/// Default comparison tolerance per scalar type (manif's convention).
template <class Scalar> constexpr Scalar defaultTolerance() noexcept;
template <> constexpr double defaultTolerance<double>() noexcept { return 1e-9; }
template <> constexpr float defaultTolerance<float>() noexcept { return 1e-5f; }

namespace detail {

template <class Scalar> constexpr Scalar pi() noexcept {
  return static_cast<Scalar>(3.141592653589793238462643383279502884L);
}

template <class T> std::string toText(const T& value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

[[noreturn]] inline void fail(const std::string& parameter, const std::string& what) {
  throw std::invalid_argument("unicycle: " + parameter + " " + what);
}

/// True when every entry is finite: x·0 is 0 for a finite x and NaN for ±∞ or NaN, so the sum
/// of the x·0 is 0 exactly when all are finite (no branch per entry, and no overflow).
template <class Derived> bool allFinite(const Eigen::MatrixBase<Derived>& m) noexcept {
  return (m.array() * typename Derived::Scalar(0)).sum() == typename Derived::Scalar(0);
}

/// The same for a list of scalars and fixed-size vectors.
template <class Scalar> bool allFiniteScalars(std::initializer_list<Scalar> values) noexcept {
  Scalar sum = 0;
  for (Scalar v : values) sum += v * Scalar(0);
  return sum == Scalar(0);
}

template <class Scalar, std::enable_if_t<std::is_arithmetic_v<Scalar>, int> = 0>
void requireFinite(const std::string& parameter, Scalar value) {
  if (!std::isfinite(value)) fail(parameter, "must be finite, got " + toText(value));
}

template <class Derived>
void requireFinite(const std::string& parameter, const Eigen::MatrixBase<Derived>& m) {
  if (!allFinite(m)) fail(parameter, "must have only finite entries");
}

template <class Scalar> void requirePositive(const std::string& parameter, Scalar value) {
  requireFinite(parameter, value);
  if (!(value > Scalar(0))) fail(parameter, "must be > 0, got " + toText(value));
}

/// Throws unless m is finite, symmetric (relative tolerance) and positive definite.
template <class Scalar>
void requireSymmetricPositiveDefinite(const std::string& parameter, const Matrix2<Scalar>& m) {
  requireFinite(parameter, m);
  const Scalar scale = m.cwiseAbs().maxCoeff();
  if (std::abs(m(0, 1) - m(1, 0)) > Scalar(16) * std::numeric_limits<Scalar>::epsilon() * scale)
    fail(parameter, "must be symmetric, got off-diagonal entries " + toText(m(0, 1)) + " and " +
                        toText(m(1, 0)));
  // A symmetric 2x2 matrix is positive definite iff m00 > 0 and det > 0 (Sylvester).
  const Scalar det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  if (!(m(0, 0) > Scalar(0)) || !(det > Scalar(0))) {
    const Scalar mean = (m(0, 0) + m(1, 1)) / 2;
    const Scalar radius = std::hypot((m(0, 0) - m(1, 1)) / 2, m(0, 1));
    fail(parameter, "must be positive definite (smallest eigenvalue > 0), got smallest eigenvalue " +
                        toText(mean - radius));
  }
}

}  // namespace detail
}  // namespace unicycle
