// A configuration's problem: what validate() returns and what the constructors raise, as an
// InvalidArgument or, without exceptions, through the handler a firmware sets
// (docs/guide/firmware.md).
#pragma once

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

/// Without exceptions (-fno-exceptions, or UNICYCLE_NO_EXCEPTIONS defined by hand) every throw
/// site calls the problem handler instead (setProblemHandler), and nothing else changes.
#if !defined(UNICYCLE_NO_EXCEPTIONS) && !defined(__cpp_exceptions) && !defined(__EXCEPTIONS)
#define UNICYCLE_NO_EXCEPTIONS
#endif

namespace unicycle {

/// The library's error for a value outside its documented bounds, thrown at construction and
/// configuration (never on a per-step path); its message names the parameter and the bound.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// What a value must be, the kind of a Problem.
enum class Requirement : std::uint8_t {
  kNone = 0,           ///< no problem
  kFinite,             ///< finite; `value` is what it was
  kFiniteEntries,      ///< a vector or matrix of finite entries
  kPositive,           ///< > 0
  kAtLeast,            ///< ≥ `lowest`
  kAtMost,             ///< ≤ `highest`
  kInRange,            ///< in [`lowest`, `highest`]
  kSymmetric,          ///< a symmetric matrix; `value` and `other` are its off-diagonal entries
  kPositiveDefinite,   ///< positive definite; `value` is the smallest eigenvalue
  kLargestEigenvalue,  ///< largest eigenvalue ≤ `highest`; `value` is the largest
  kSampleCount,        ///< at most `highest` periods of `other` s; `value` is the count
  kRateTimesPeriod,    ///< a rate times the period `other` at most 1; `value` is the rate
  kOther,              ///< as `text` says (with `value` when `has_value`)
};

/// The first problem a validate() finds: the field, what it must be, the bound and the value.
/// False when there is none. Built without allocating (the names are copied into fixed buffers,
/// truncated beyond them); message() writes it out as an InvalidArgument's text.
struct Problem {
  static constexpr std::size_t kFieldCapacity = 63;
  static constexpr std::size_t kTextCapacity = 127;

  Requirement requirement = Requirement::kNone;
  bool has_value = false;                        ///< kOther: `value` belongs to the message
  std::array<char, kFieldCapacity + 1> field{};  ///< the parameter, e.g. "traction.filter_time"
  std::array<char, kTextCapacity + 1> text{};    ///< kOther: what it must be; kInRange: a named upper bound
  double value = 0;                              ///< the value found
  double other = 0;                              ///< a second value (see Requirement)
  double lowest = 0, highest = 0;                ///< the bounds
  const char* unit = "";                         ///< of the bounds ("s", "m/s"), or empty

  Problem() = default;
  Problem(std::string_view field_name, Requirement what, double found = 0) noexcept : requirement(what), value(found) {
    copy(field_name, field);
  }

  explicit operator bool() const noexcept { return requirement != Requirement::kNone; }
  /// The parameter's name.
  std::string_view fieldName() const noexcept { return field.data(); }
  /// kOther's text, or the name of kInRange's upper bound (empty for a number).
  std::string_view textValue() const noexcept { return text.data(); }
  /// Sets text (copied, truncated to kTextCapacity).
  Problem& withText(std::string_view what) noexcept {
    copy(what, text);
    return *this;
  }

  /// Appends to the field's name (".position" after "initial_pose"), truncated to kFieldCapacity.
  Problem& appendField(std::string_view suffix) noexcept {
    std::size_t n = 0;
    while (field[n] != '\0') ++n;
    for (std::size_t i = 0; i < suffix.size() && n < kFieldCapacity; ++i) field[n++] = suffix[i];
    field[n] = '\0';
    return *this;
  }

  /// "unicycle: <field> must ...": the message of the InvalidArgument the problem raises.
  std::string message() const;

 private:
  template <std::size_t N>
  static void copy(std::string_view from, std::array<char, N>& to) noexcept {
    const std::size_t n = from.size() < N - 1 ? from.size() : N - 1;
    for (std::size_t i = 0; i < n; ++i) to[i] = from[i];
    to[n] = '\0';
  }
};

/// Called with the problem at every throw site when the library is built without exceptions
/// (UNICYCLE_NO_EXCEPTIONS). It must not return (log, then reset or halt); if it does, the
/// library calls std::abort().
using ProblemHandler = void (*)(const Problem&);

namespace detail {
inline std::atomic<ProblemHandler> problem_handler{nullptr};

#ifndef UNICYCLE_NO_EXCEPTIONS
template <class T>
std::string toText(const T& value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

/// A bound as a message shows it: 0.9, not the 0.90000000000000002 of toText's 17 digits.
inline std::string boundText(double bound) {
  std::ostringstream out;
  out.precision(15);
  out << bound;
  return out.str();
}
#else
/// Without exceptions (firmware) a number is written with 9 significant digits, as %.9g would,
/// by arithmetic alone: iostreams, a printf with floating point or libm's pow and log10 cost
/// more flash than the Controller's checks (docs/guide/firmware.md).
inline std::string compactText(double x) {
  if (std::isnan(x)) return "nan";
  std::string out = std::signbit(x) ? "-" : "";
  x = std::abs(x);
  if (std::isinf(x)) return out + "inf";
  if (x == 0) return out + "0";
  // x = m 10^exponent with 1 <= m < 10; m's rounding over the steps (below 1e-13) is far under
  // the ninth digit's.
  int exponent = 0;
  double m = x;
  for (; m >= 10; m /= 10) ++exponent;
  for (; m < 1; m *= 10) --exponent;
  auto digits = static_cast<std::uint32_t>(m * 1e8 + 0.5);
  if (digits >= 1000000000u) digits /= 10, ++exponent;
  char text[10];
  for (int i = 8; i >= 0; --i, digits /= 10) text[i] = static_cast<char>('0' + digits % 10);
  int last = 8;
  while (last > 0 && text[last] == '0') --last;
  if (exponent < -4 || exponent > 8) {  // d.ddde±XX, as %g from 10^-5 and 10^9
    out += text[0];
    if (last > 0) out += '.' + std::string(text + 1, text + last + 1);
    const int e = exponent < 0 ? -exponent : exponent;
    return out + (exponent < 0 ? "e-" : "e+") + (e < 10 ? "0" : "") + std::to_string(e);
  }
  if (exponent < 0)
    return out + "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + std::string(text, text + last + 1);
  out += std::string(text, text + exponent + 1);
  if (last > exponent) out += '.' + std::string(text + exponent + 1, text + last + 1);
  return out;
}
template <class T>
std::string toText(const T& value) {
  return compactText(static_cast<double>(value));
}
inline std::string boundText(double bound) { return compactText(bound); }
#endif

/// Raises the problem: throws InvalidArgument, or without exceptions calls the handler.
[[noreturn]] inline void raise(const Problem& problem) {
#ifdef UNICYCLE_NO_EXCEPTIONS
  if (const ProblemHandler handler = problem_handler.load()) handler(problem);
  std::abort();
#else
  throw InvalidArgument(problem.message());
#endif
}

/// Raises the problem if there is one (a validate()'s result, at a constructor).
inline void require(const Problem& problem) {
  if (problem) raise(problem);
}

// Parameter names are taken as string views: a check that passes builds no string.
/// A problem stated in words of its own (`what`, after the parameter's name).
[[noreturn]] inline void fail(std::string_view parameter, const std::string& what) {
#ifdef UNICYCLE_NO_EXCEPTIONS
  raise(Problem(parameter, Requirement::kOther).withText(what));
#else
  throw InvalidArgument("unicycle: " + std::string(parameter) + " " + what);
#endif
}
}  // namespace detail

/// Sets the handler every throw site calls without exceptions; returns the one before.
inline ProblemHandler setProblemHandler(ProblemHandler handler) noexcept {
  return detail::problem_handler.exchange(handler);
}

inline std::string Problem::message() const {
  using detail::boundText;
  using detail::toText;
  const std::string got = ", got " + toText(value);
  const std::string in_unit = *unit ? std::string(" ") + unit : std::string();
  std::string what;
  switch (requirement) {
    case Requirement::kNone:
      return "no problem";
    case Requirement::kFinite:
      what = "must be finite" + got;
      break;
    case Requirement::kFiniteEntries:
      what = "must have only finite entries";
      break;
    case Requirement::kPositive:
      what = "must be > 0" + got;
      break;
    case Requirement::kAtLeast:
      what = "must be ≥ " + boundText(lowest) + in_unit + got;
      break;
    case Requirement::kAtMost:
      what = "must be ≤ " + toText(highest) + in_unit + got;
      break;
    case Requirement::kInRange:
      what = "must be in [" + boundText(lowest) + ", " +
             (text[0] ? std::string(textValue()) + " = " + toText(highest) : boundText(highest)) + "]" + in_unit + got;
      break;
    case Requirement::kSymmetric:
      what = "must be symmetric, got off-diagonal entries " + toText(value) + " and " + toText(other);
      break;
    case Requirement::kPositiveDefinite:
      what = "must be positive definite (smallest eigenvalue > 0), got smallest eigenvalue " + toText(value);
      break;
    case Requirement::kLargestEigenvalue:
      what = "must have its largest eigenvalue ≤ " + toText(highest) + got;
      break;
    case Requirement::kSampleCount:
      what = "must be at most " + toText(highest) + " periods of " + toText(other) + " s, got " + toText(value) +
             " periods";
      break;
    case Requirement::kRateTimesPeriod:
      what = "times the period must be at most 1, got " + toText(value) + " 1/s at period " + toText(other) + " s";
      break;
    case Requirement::kOther:
      what = std::string(textValue()) + (has_value ? got : std::string());
      break;
  }
  return "unicycle: " + std::string(fieldName()) + " " + what;
}

}  // namespace unicycle
