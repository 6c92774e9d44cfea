// Time-parameterised references X_d(t) with Ẋ_d and Ẍ_d, and their breakpoints.
//
// A reference may have corners (the paper's square: Ẋ_d jumps). At a breakpoint the value from
// either side is available, so that an integrator stepping up to a corner uses the segment it is
// on and pays no O(h) error there.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/so2.hpp"

#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

namespace unicycle {

/// Which way the robot faces while it follows a reference, when the reference says so.
enum class Direction : int {
  kBackward = -1,  ///< the robot faces against Ẋ_d: it drives the reference in reverse
  kAny = 0,        ///< the reference does not say; the law (or the Controller) chooses
  kForward = 1,    ///< the robot faces along Ẋ_d
};

/// X_d, Ẋ_d, Ẍ_d at one instant, the direction of travel when the reference carries one, and
/// the robot's heading and its rate when the reference carries them (a turn in place: Ẋ_d = 0,
/// heading turning at yaw_rate). A law takes the reference heading where Ẋ_d does not define
/// one: the geometric law where it holds a heading (at rest), the posture-error baselines always.
template <class Scalar>
struct ReferenceState {
  // Zeros as (0, 0), which the Controller's step inlines (docs/performance.md).
  Vector2<Scalar> position = Vector2<Scalar>(Scalar(0), Scalar(0));
  Vector2<Scalar> velocity = Vector2<Scalar>(Scalar(0), Scalar(0));
  Vector2<Scalar> acceleration = Vector2<Scalar>(Scalar(0), Scalar(0));
  Direction direction = Direction::kAny;
  bool has_heading = false;             ///< heading and yaw_rate are the reference's (otherwise unused)
  SO2<Scalar> heading = SO2<Scalar>();  ///< the way the robot is to face
  Scalar yaw_rate = 0;                  ///< its rate [rad/s]
};

/// Which one-sided limit to take at a breakpoint. kLeft takes the segment (a, t], as in the
/// paper's tables ("0 < t ≤ 30"); kRight takes [t, b).
enum class Side : int { kLeft = 0, kRight = 1 };

/// A reference whose state at one time is already evaluated: evaluate(time, kRight) returns
/// that state, any other time or side evaluates the reference. The robots of a bank that are on
/// schedule, and a simulation's log, share one evaluation per period with the Controller.
template <class Ref, class Scalar>
struct EvaluatedAt {
  const Ref& reference;
  Time time;
  const ReferenceState<Scalar>& state;
  ReferenceState<Scalar> evaluate(Time t, Side side) const noexcept {
    return t == time && side == Side::kRight ? state : reference.evaluate(t, side);
  }
};

/// What a piecewise reference does after its last segment.
enum class AfterEnd : int {
  kExtrapolate = 0,  ///< keep following the last segment's polynomial
  kHold = 1,         ///< stay at the end position, at rest
};

/// A piecewise polynomial reference of degree ≤ 5 per segment, in local time τ = t − start.
template <class Scalar_>
class PiecewisePolynomial {
 public:
  using Scalar = Scalar_;
  static constexpr int kMaxDegree = 5;
  using Coefficients = Eigen::Matrix<Scalar, 2, kMaxDegree + 1>;  // column k: coefficient of τ^k

  using TurnCoefficients = Eigen::Matrix<Scalar, 1, kMaxDegree + 1>;  // column k: coefficient of τ^k

  struct Segment {
    Scalar start;
    Scalar end;
    Coefficients coefficients;
    int degree = kMaxDegree;  ///< highest non-zero column; set by the constructor
    /// The direction of travel this segment says; kAny: the reference's (direction()).
    Direction direction = Direction::kAny;
    /// A heading of its own (a turn in place): heading(τ) = heading · exp(φ(τ)), φ the
    /// polynomial `turn` in τ, so that the heading never wraps however far it turns.
    bool has_heading = false;
    SO2<Scalar> heading = SO2<Scalar>();
    TurnCoefficients turn = TurnCoefficients::Zero();
  };

  /// Segments must be contiguous (each starts where the previous ends) with end > start.
  explicit PiecewisePolynomial(std::vector<Segment> segments, AfterEnd after = AfterEnd::kExtrapolate)
      : segments_(std::move(segments)), after_(after) {
    if (segments_.empty()) detail::fail("segments", "must not be empty");
    for (std::size_t i = 0; i < segments_.size(); ++i) {
      const Segment& s = segments_[i];
      detail::requireFinite("segments[" + std::to_string(i) + "].start", s.start);
      detail::requireFinite("segments[" + std::to_string(i) + "].end", s.end);
      detail::requireFinite("segments[" + std::to_string(i) + "].coefficients", s.coefficients);
      if (!(s.end > s.start))
        detail::fail("segments[" + std::to_string(i) + "]",
                     "must have end > start, got [" + detail::toText(s.start) + ", " + detail::toText(s.end) + "]");
      if (i > 0 && s.start != segments_[i - 1].end)
        detail::fail("segments[" + std::to_string(i) + "].start",
                     "must equal the previous segment's end " + detail::toText(segments_[i - 1].end));
      requireDirection("segments[" + std::to_string(i) + "].direction", s.direction);
      if (s.has_heading) {
        detail::requireFinite("segments[" + std::to_string(i) + "].turn", s.turn);
        const Scalar c = s.heading.cos(), n = s.heading.sin();
        if (!(std::abs(c * c + n * n - 1) <= Scalar(1e3) * std::numeric_limits<Scalar>::epsilon()))
          detail::fail("segments[" + std::to_string(i) + "].heading", "must be a rotation (cos² + sin² = 1)");
      }
    }
    for (Segment& s : segments_) {  // evaluate only up to the degree each segment has
      s.degree = 0;
      for (int k = kMaxDegree; k > 0; --k)
        if (s.coefficients.col(k).cwiseAbs().maxCoeff() != Scalar(0)) {
          s.degree = k;
          break;
        }
    }
  }

  Scalar startTime() const noexcept { return segments_.front().start; }
  Scalar endTime() const noexcept { return segments_.back().end; }
  AfterEnd afterEnd() const noexcept { return after_; }
  /// The direction of travel every state of this reference says (kAny: it says none).
  Direction direction() const noexcept { return direction_; }
  void setDirection(Direction direction) {
    requireDirection("direction", direction);
    direction_ = direction;
  }
  /// Whether a segment carries a heading of its own (a turn in place).
  bool hasHeading() const noexcept {
    return std::any_of(segments_.begin(), segments_.end(), [](const Segment& s) { return s.has_heading; });
  }
  const std::vector<Segment>& segments() const noexcept { return segments_; }

  /// Every instant where the reference or a derivative may jump: segment boundaries.
  std::vector<Scalar> breakpoints() const {
    std::vector<Scalar> out;
    out.reserve(segments_.size() + 1);
    out.push_back(startTime());
    for (const Segment& s : segments_) out.push_back(s.end);
    return out;
  }

  /// The state at time t (kept in double for every Scalar; the polynomial is evaluated in the
  /// segment's local time τ = t − start, so a float reference keeps its precision late in a run).
  ReferenceState<Scalar> evaluate(Time t, Side side = Side::kLeft) const noexcept {
    if (after_ == AfterEnd::kHold && (t > endTime() || (t == endTime() && side == Side::kRight))) {
      const Segment& last = segments_.back();
      const ReferenceState<Scalar> end = evaluateSegment(last, endTime());
      ReferenceState<Scalar> rest;
      rest.position = end.position;
      rest.direction = last.direction != Direction::kAny ? last.direction : direction_;
      rest.has_heading = end.has_heading;
      rest.heading = end.heading;
      return rest;
    }
    const Segment& s = segments_[findSegment(t, side)];
    ReferenceState<Scalar> state = evaluateSegment(s, t);
    state.direction = s.direction != Direction::kAny ? s.direction : direction_;
    return state;
  }

 private:
  static void requireDirection(const std::string& name, Direction direction) {
    if (direction != Direction::kAny && direction != Direction::kForward && direction != Direction::kBackward)
      detail::fail(name, "must be kAny, kForward or kBackward");
  }

  std::size_t findSegment(Time t, Side side) const noexcept {
    // First segment whose end is ≥ t (kLeft) or > t (kRight); clamp to the ends.
    const auto it = side == Side::kLeft ? std::lower_bound(segments_.begin(), segments_.end(), t,
                                                           [](const Segment& s, Time x) { return Time(s.end) < x; })
                                        : std::upper_bound(segments_.begin(), segments_.end(), t,
                                                           [](Time x, const Segment& s) { return x < Time(s.end); });
    if (it == segments_.end()) return segments_.size() - 1;
    return static_cast<std::size_t>(it - segments_.begin());
  }

  static ReferenceState<Scalar> evaluateSegment(const Segment& s, Time t) noexcept {
    const Scalar tau = static_cast<Scalar>(t - Time(s.start));
    const Coefficients& c = s.coefficients;
    // Horner for the value and its first two derivatives.
    Vector2<Scalar> p = c.col(s.degree), dp = Vector2<Scalar>::Zero(), ddp = Vector2<Scalar>::Zero();
    for (int k = s.degree - 1; k >= 0; --k) {
      ddp = ddp * tau + 2 * dp;
      dp = dp * tau + p;
      p = p * tau + c.col(k);
    }
    ReferenceState<Scalar> out{p, dp, ddp};
    if (s.has_heading) {
      Scalar phi = s.turn(kMaxDegree), rate = 0;
      for (int k = kMaxDegree - 1; k >= 0; --k) {
        rate = rate * tau + phi;
        phi = phi * tau + s.turn(k);
      }
      out.has_heading = true;
      out.heading = s.heading * turnBy(phi);
      out.yaw_rate = rate;
    }
    return out;
  }

  /// exp(φ): by its Taylor series below 0.05 rad, where a segment of a trajectory turns (each
  /// series' first omitted term is below 1e-17 there), by cos and sin otherwise.
  static SO2<Scalar> turnBy(Scalar phi) noexcept {
    if (std::abs(phi) < Scalar(0.05)) {
      const Scalar a2 = phi * phi;
      const Scalar c = 1 - a2 / 2 * (1 - a2 / 12 * (1 - a2 / 30 * (1 - a2 / 56)));
      const Scalar s = phi * (1 - a2 / 6 * (1 - a2 / 20 * (1 - a2 / 42 * (1 - a2 / 72))));
      return SO2<Scalar>::fromCosSinUnchecked(c, s);
    }
    return SO2<Scalar>(phi);
  }

  std::vector<Segment> segments_;
  AfterEnd after_;
  Direction direction_ = Direction::kAny;
};

/// X_d = c + ρ (cos(ω t + φ), sin(ω t + φ)): a circle at constant speed |ω| ρ.
template <class Scalar_>
class Circle {
 public:
  using Scalar = Scalar_;

  Circle(const Vector2<Scalar>& center, Scalar radius, Scalar angular_rate, Scalar phase = 0)
      : center_(center), radius_(radius), rate_(angular_rate), phase_(phase) {
    detail::requireFinite("center", center);
    detail::requirePositive("radius", radius);
    detail::requireFinite("angular_rate", angular_rate);
    if (angular_rate == Scalar(0)) detail::fail("angular_rate", "must be non-zero");
    detail::requireFinite("phase", phase);
  }

  const Vector2<Scalar>& center() const noexcept { return center_; }
  Scalar radius() const noexcept { return radius_; }
  Scalar angularRate() const noexcept { return rate_; }
  Scalar phase() const noexcept { return phase_; }
  std::vector<Scalar> breakpoints() const { return {}; }

  ReferenceState<Scalar> evaluate(Time t, Side = Side::kLeft) const noexcept {
    const Scalar a = detail::angleAt(rate_, t, phase_);  // ω t + φ
    const Vector2<Scalar> radial(std::cos(a), std::sin(a));
    const Vector2<Scalar> tangent(-radial.y(), radial.x());
    return {center_ + radius_ * radial, radius_ * rate_ * tangent, -radius_ * rate_ * rate_ * radial};
  }

 private:
  Vector2<Scalar> center_;
  Scalar radius_, rate_, phase_;
};

/// Any of the library's references, dispatched without virtual calls.
template <class Scalar_>
class Reference {
 public:
  using Scalar = Scalar_;
  Reference(PiecewisePolynomial<Scalar> p) : impl_(std::move(p)) {}  // NOLINT: implicit on purpose
  Reference(Circle<Scalar> c) : impl_(std::move(c)) {}               // NOLINT

  ReferenceState<Scalar> evaluate(Time t, Side side = Side::kLeft) const noexcept {
    return std::visit([&](const auto& r) { return r.evaluate(t, side); }, impl_);
  }
  std::vector<Scalar> breakpoints() const {
    return std::visit([](const auto& r) { return r.breakpoints(); }, impl_);
  }
  const std::variant<PiecewisePolynomial<Scalar>, Circle<Scalar>>& variant() const noexcept { return impl_; }

 private:
  std::variant<PiecewisePolynomial<Scalar>, Circle<Scalar>> impl_;
};

using PiecewisePolynomiald = PiecewisePolynomial<double>;
using PiecewisePolynomialf = PiecewisePolynomial<float>;
using Circled = Circle<double>;
using Circlef = Circle<float>;
using Referenced = Reference<double>;
using Referencef = Reference<float>;

}  // namespace unicycle
