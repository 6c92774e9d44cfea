// Shared types, status codes and validation helpers.
#pragma once

#include <Eigen/Core>

#include <atomic>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include "unicycle/problem.hpp"

/// On the functions of one control period (the Controller's step and what it calls): inlined
/// into the caller even when the caller links the compiled library, where the explicit
/// instantiations would otherwise leave every one of them a call. Only in optimised builds: at
/// -O0 (a debug build, the sanitizer build of the tests) the calls stay, for the debugger and
/// because forced inlining of unoptimised code only makes it slower.
#if (defined(__GNUC__) || defined(__clang__)) && defined(__OPTIMIZE__)
#define UNICYCLE_HOT_INLINE __attribute__((always_inline)) inline
#else
#define UNICYCLE_HOT_INLINE inline
#endif

/// On a function that must stay a call: a path of its own that, inlined, would push its
/// caller's hot path past the inliner's budget.
#if defined(__GNUC__) || defined(__clang__)
#define UNICYCLE_NOINLINE __attribute__((noinline))
#else
#define UNICYCLE_NOINLINE
#endif

namespace unicycle {

template <class Scalar>
using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
template <class Scalar>
using Vector4 = Eigen::Matrix<Scalar, 4, 1>;
template <class Scalar>
using Matrix2 = Eigen::Matrix<Scalar, 2, 2>;
template <class Scalar>
using Matrix4 = Eigen::Matrix<Scalar, 4, 4>;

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
  /// An input or an intermediate of the law (an estimate, u, u̇, the command) was beyond the
  /// library's range (magnitude above kLargestMagnitude, or not finite): the command is zero and
  /// no state was changed. Finite inputs reach this status when their consequences would
  /// overflow, e.g. a measured position of 1e160.
  kOutOfRange = 5,
  /// The time of a step was not later than the time of the step before: the command is zero and
  /// no state was changed (no period is integrated that did not happen).
  kTimeNotIncreasing = 6,
  /// The robot does not move as its commands ask (a wheel spinning on a slippery floor, the robot
  /// pushed or held): the estimates are held and the yaw rate limited until it moves as asked
  /// again (controller/traction.hpp). The command is the law's; not a fault.
  kTractionLost = 7,
};

inline const char* toString(Status status) noexcept {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kDegenerateReference:
      return "degenerate_reference";
    case Status::kNonFiniteInput:
      return "non_finite_input";
    case Status::kInvalidHeading:
      return "invalid_heading";
    case Status::kStopped:
      return "stopped";
    case Status::kOutOfRange:
      return "out_of_range";
    case Status::kTimeNotIncreasing:
      return "time_not_increasing";
    case Status::kTractionLost:
      return "traction_lost";
  }
  return "unknown";
}

/// True for the statuses that reject the call: zero command, no state changed.
constexpr bool isFault(Status status) noexcept {
  return status == Status::kNonFiniteInput || status == Status::kInvalidHeading || status == Status::kOutOfRange ||
         status == Status::kTimeNotIncreasing;
}

/// Time is kept in double for every scalar type: a float controller running for a day at 1 kHz
/// (8.64e7 samples) would otherwise lose the sample spacing (float's spacing at 86400 s is
/// 7.8 ms). References and plants turn it into local time (τ = t − segment start, angles reduced
/// to one turn) before anything is computed in Scalar.
using Time = double;

/// The range of every per-step quantity: positions [m], velocities [m/s], accelerations,
/// estimates and commands whose magnitude exceeds this are out of range (Status::kOutOfRange).
/// With gains up to kLargestGain, every intermediate of the law stays finite in float
/// (1e9 · 1e6 = 1e15, its square 1e30 < 3.4e38).
constexpr double kLargestMagnitude = 1e9;
/// The largest gain (K_P, k_r, Γ1, Γ2 eigenvalues) the configuration accepts [1/s, 1/s²].
constexpr double kLargestGain = 1e6;
/// The largest number of samples (or integration steps) of one run: 2^40 ≈ 1.1e12, so that
/// sample counts and their products never overflow a 64-bit index.
constexpr double kLargestSampleCount = 1099511627776.0;

/// Progress and cancellation of a long run, shared with another thread (a binding that keeps
/// an interpreter responsive, a GUI): the run adds to `done` and looks at `cancel` once every
/// kChunk samples, never per sample.
struct RunControl {
  static constexpr long long kChunk = 4096;
  std::atomic<long long> total{0};  ///< the samples the run will do, set by the run as it starts
  std::atomic<long long> done{0};   ///< samples completed so far, every run of a batch added up
  std::atomic<bool> cancel{false};  ///< set by another thread: the run stops at its next chunk

  /// For a run's loop after its sample k (from 0): adds a completed chunk to `done`; false when
  /// the run is to stop.
  bool completed(long long k) noexcept {
    if ((k + 1) % kChunk != 0) return true;
    done += kChunk;
    return !cancel;
  }
  /// For a run of n samples that reached its end: adds the last, partial chunk.
  void finish(long long n) noexcept { done += n % kChunk; }
};

/// Default comparison tolerance per scalar type (manif's convention).
template <class Scalar>
constexpr Scalar defaultTolerance() noexcept;
template <>
constexpr double defaultTolerance<double>() noexcept {
  return 1e-9;
}
template <>
constexpr float defaultTolerance<float>() noexcept {
  return 1e-5f;
}

namespace detail {

template <class Scalar>
constexpr Scalar pi() noexcept {
  return static_cast<Scalar>(3.141592653589793238462643383279502884L);
}

/// True when every entry is finite: x·0 is 0 for a finite x and NaN for ±∞ or NaN, so the sum
/// of the x·0 is 0 exactly when all are finite (no branch per entry, and no overflow).
template <class Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& m) noexcept {
  return (m.array() * typename Derived::Scalar(0)).sum() == typename Derived::Scalar(0);
}

/// A tag for the per-step calls of a caller that has checked their inputs itself (the
/// Controller, for its estimator, tracker and limiter): the same result without the tests
/// repeated. What "checked" means is stated at each such overload.
struct CheckedInputs {};

/// The same for a list of scalars and fixed-size vectors.
template <class Scalar>
UNICYCLE_HOT_INLINE bool allFiniteScalars(std::initializer_list<Scalar> values) noexcept {
  Scalar sum = 0;
  for (Scalar v : values) sum += v * Scalar(0);
  return sum == Scalar(0);
}

/// True when every value's magnitude is at most kLargestMagnitude (false for NaN and ±∞), with
/// no branch per entry.
template <class Scalar>
UNICYCLE_HOT_INLINE bool allInRange(std::initializer_list<Scalar> values) noexcept {
  bool ok = true;
  for (Scalar v : values) ok &= std::abs(v) <= static_cast<Scalar>(kLargestMagnitude);
  return ok;
}

/// The checks of a validate(): each keeps the first problem and is skipped after it, so that
/// validate() returns the first problem, as the constructors raise it.
class Check {
 public:
  template <class Scalar, std::enable_if_t<std::is_arithmetic_v<Scalar>, int> = 0>
  UNICYCLE_NOINLINE Check& finite(std::string_view field, Scalar value) noexcept {
    if (ok() && !std::isfinite(value)) problem_ = Problem(field, Requirement::kFinite, double(value));
    return *this;
  }
  template <class Derived>
  UNICYCLE_NOINLINE Check& finite(std::string_view field, const Eigen::MatrixBase<Derived>& m) noexcept {
    if (ok() && !allFinite(m)) problem_ = Problem(field, Requirement::kFiniteEntries);
    return *this;
  }
  template <class Scalar>
  UNICYCLE_NOINLINE Check& positive(std::string_view field, Scalar value) noexcept {
    finite(field, value);
    if (ok() && !(value > Scalar(0))) problem_ = Problem(field, Requirement::kPositive, double(value));
    return *this;
  }
  template <class Scalar>
  UNICYCLE_NOINLINE Check& atMost(std::string_view field, Scalar value, double bound, const char* unit = "") noexcept {
    if (ok() && !(value <= static_cast<Scalar>(bound))) {
      problem_ = Problem(field, Requirement::kAtMost, double(value));
      problem_.highest = bound;
      problem_.unit = unit;
    }
    return *this;
  }
  /// Not NaN and ≥ bound (+∞ passes).
  template <class Scalar>
  UNICYCLE_NOINLINE Check& atLeast(std::string_view field, Scalar value, double bound, const char* unit = "") noexcept {
    if (ok() && !(value >= static_cast<Scalar>(bound))) {
      problem_ = Problem(field, Requirement::kAtLeast, double(value));
      problem_.lowest = bound;
      problem_.unit = unit;
    }
    return *this;
  }
  /// Finite and in [lowest, highest]; `unit` ("s", "m") follows the interval in the message,
  /// and `highest_name` names an upper bound that is another field ("max_speed").
  template <class Scalar>
  UNICYCLE_NOINLINE Check& inRange(std::string_view field, Scalar value, double lowest, double highest,
                                   const char* unit = "", std::string_view highest_name = {}) noexcept {
    finite(field, value);
    if (ok() && !(value >= static_cast<Scalar>(lowest) && value <= static_cast<Scalar>(highest))) {
      problem_ = Problem(field, Requirement::kInRange, double(value));
      problem_.lowest = lowest;
      problem_.highest = highest;
      problem_.unit = unit;
      problem_.withText(highest_name);
    }
    return *this;
  }
  /// A gain: finite, > 0 and at most kLargestGain.
  template <class Scalar>
  UNICYCLE_NOINLINE Check& gain(std::string_view field, Scalar value) noexcept {
    return positive(field, value).atMost(field, value, kLargestGain);
  }
  /// Finite, symmetric (relative tolerance) and positive definite.
  template <class Scalar>
  UNICYCLE_NOINLINE Check& symmetricPositiveDefinite(std::string_view field, const Matrix2<Scalar>& m) noexcept {
    finite(field, m);
    if (!ok()) return *this;
    const Scalar scale = m.cwiseAbs().maxCoeff();
    if (std::abs(m(0, 1) - m(1, 0)) > Scalar(16) * std::numeric_limits<Scalar>::epsilon() * scale) {
      problem_ = Problem(field, Requirement::kSymmetric, double(m(0, 1)));
      problem_.other = double(m(1, 0));
      return *this;
    }
    // A symmetric 2x2 matrix is positive definite iff m00 > 0 and det > 0 (Sylvester).
    const Scalar det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    if (!(m(0, 0) > Scalar(0)) || !(det > Scalar(0))) {
      const Scalar mean = (m(0, 0) + m(1, 1)) / 2, radius = std::hypot((m(0, 0) - m(1, 1)) / 2, m(0, 1));
      problem_ = Problem(field, Requirement::kPositiveDefinite, double(mean - radius));
    }
    return *this;
  }
  /// A gain matrix: symmetric positive definite with its largest eigenvalue at most kLargestGain.
  template <class Scalar>
  UNICYCLE_NOINLINE Check& gainMatrix(std::string_view field, const Matrix2<Scalar>& m) noexcept {
    symmetricPositiveDefinite(field, m);
    if (!ok()) return *this;
    const Scalar largest = (m(0, 0) + m(1, 1)) / 2 + std::hypot((m(0, 0) - m(1, 1)) / 2, m(0, 1));
    if (!(largest <= static_cast<Scalar>(kLargestGain))) {
      problem_ = Problem(field, Requirement::kLargestEigenvalue, double(largest));
      problem_.highest = kLargestGain;
    }
    return *this;
  }
  /// A count of samples or steps, duration / period, within kLargestSampleCount.
  template <class Scalar>
  UNICYCLE_NOINLINE Check& sampleCount(std::string_view field, Scalar duration, Scalar period) noexcept {
    const double count = double(duration) / double(period);
    if (ok() && !(count <= kLargestSampleCount)) {
      problem_ = Problem(field, Requirement::kSampleCount, count);
      problem_.highest = kLargestSampleCount;
      problem_.other = double(period);
    }
    return *this;
  }
  /// A rate [1/s] times the period at most 1.
  template <class Scalar>
  UNICYCLE_NOINLINE Check& rateTimesPeriod(std::string_view field, Scalar rate, Scalar period) noexcept {
    if (ok() && !(rate * period <= 1)) {
      problem_ = Problem(field, Requirement::kRateTimesPeriod, double(rate));
      problem_.other = double(period);
    }
    return *this;
  }
  /// `holds`, or the problem stated by `what` (after the field's name).
  UNICYCLE_NOINLINE Check& that(bool holds, std::string_view field, std::string_view what) noexcept {
    if (ok() && !holds) problem_ = Problem(field, Requirement::kOther).withText(what);
    return *this;
  }
  /// `holds`, or the problem stated by `what`, then ", got <value>".
  template <class Scalar>
  UNICYCLE_NOINLINE Check& that(bool holds, std::string_view field, std::string_view what, Scalar value) noexcept {
    if (ok() && !holds) {
      problem_ = Problem(field, Requirement::kOther, double(value)).withText(what);
      problem_.has_value = true;
    }
    return *this;
  }
  /// A part's own validate().
  UNICYCLE_NOINLINE Check& add(const Problem& part) noexcept {
    if (ok() && part) problem_ = part;
    return *this;
  }

  bool ok() const noexcept { return !problem_; }
  const Problem& problem() const noexcept { return problem_; }

 private:
  Problem problem_;
};

// The checks of the constructors and functions that are not a configuration's validate():
// each raises its problem at once.
template <class Scalar, std::enable_if_t<std::is_arithmetic_v<Scalar>, int> = 0>
void requireFinite(std::string_view parameter, Scalar value) {
  require(Check().finite(parameter, value).problem());
}
template <class Derived>
void requireFinite(std::string_view parameter, const Eigen::MatrixBase<Derived>& m) {
  require(Check().finite(parameter, m).problem());
}
template <class Scalar>
void requirePositive(std::string_view parameter, Scalar value) {
  require(Check().positive(parameter, value).problem());
}
template <class Scalar>
void requireAtMost(std::string_view parameter, Scalar value, double bound) {
  require(Check().atMost(parameter, value, bound).problem());
}
template <class Scalar>
void requireInRange(std::string_view parameter, Scalar value, double lowest, double highest, const char* unit = "") {
  require(Check().inRange(parameter, value, lowest, highest, unit).problem());
}
template <class Scalar>
void requireGain(std::string_view parameter, Scalar value) {
  require(Check().gain(parameter, value).problem());
}
template <class Scalar>
void requireGainMatrix(std::string_view parameter, const Matrix2<Scalar>& m) {
  require(Check().gainMatrix(parameter, m).problem());
}
template <class Scalar>
void requireSampleCount(std::string_view parameter, Scalar duration, Scalar period) {
  require(Check().sampleCount(parameter, duration, period).problem());
}

/// An angle rate · t in double, reduced to (−π, π] for float so that a float angle keeps its
/// precision over long runs (double keeps the plain product, bit for bit as before).
template <class Scalar>
Scalar angleAt(Scalar rate, Time t, Scalar phase = 0) noexcept {
  const Time a = Time(rate) * t + Time(phase);
  if constexpr (std::is_same_v<Scalar, double>) {
    return a;
  } else {
    return static_cast<Scalar>(std::remainder(a, 2 * pi<Time>()));
  }
}

/// The cubic Hermite on [0, h] from 0 to `delta` with slopes s0 and s1 at its ends: its
/// coefficients of τ² (c2) and τ³ (c3); those of 1 and τ are 0 and s0. A position (V a vector)
/// or an angle turned (V a scalar).
template <class V, class Scalar, class Out2, class Out3>
void cubicHermite(const V& delta, const V& s0, const V& s1, Scalar h, Out2&& c2, Out3&& c3) noexcept {
  c2 = (3 * delta / h - 2 * s0 - s1) / h;
  c3 = (-2 * delta / h + s0 + s1) / (h * h);
}

}  // namespace detail
}  // namespace unicycle
