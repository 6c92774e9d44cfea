// The rotation group SO(2), stored as the unit complex number (cos θ, sin θ).
//
//   R = [[c, -s], [s, c]],  hat(w) = [[0, -w], [w, 0]],  exp(hat(w)) = R(w),  log(R) = atan2(s, c).
//
// R maps body vectors to the inertial frame: R e1 is the robot's forward direction.
#pragma once

#include "unicycle/common.hpp"

#include <cmath>

namespace unicycle {

template <class Scalar_>
class SO2 {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using Matrix = Matrix2<Scalar>;

  /// The identity rotation.
  SO2() noexcept : c_(1), s_(0) {}

  /// exp(hat(angle)).
  explicit SO2(Scalar angle) noexcept : c_(std::cos(angle)), s_(std::sin(angle)) {}

  /// From (cos θ, sin θ), scaled onto the unit circle; throws if the pair is not finite or is
  /// (numerically) zero, where no direction is defined. A pair whose norm overflows is scaled
  /// by its larger entry first (divided by an infinite norm it was (0, 0), not a rotation).
  static SO2 fromCosSin(Scalar c, Scalar s) {
    detail::requireFinite("cos", c);
    detail::requireFinite("sin", s);
    Scalar norm = std::hypot(c, s);
    if (!(norm > std::numeric_limits<Scalar>::min()))
      detail::fail("(cos, sin)",
                   "must have a non-zero norm, got (" + detail::toText(c) + ", " + detail::toText(s) + ")");
    if (!(norm <= std::numeric_limits<Scalar>::max())) {  // finite entries whose norm overflows
      const Scalar largest = std::max(std::abs(c), std::abs(s));
      c /= largest;
      s /= largest;
      norm = std::hypot(c, s);
    }
    return SO2(c / norm, s / norm, RawTag{});
  }

  /// From a 2x2 matrix that must be a rotation: ‖MᵀM − I‖_max ≤ tolerance and det(M) > 0.
  /// The accepted matrix is projected onto SO(2) (its nearest rotation).
  static SO2 fromMatrix(const Matrix& m, Scalar tolerance = defaultTolerance<Scalar>()) {
    detail::requireFinite("matrix", m);
    const Scalar orth = (m.transpose() * m - Matrix::Identity()).cwiseAbs().maxCoeff();
    if (!(orth <= tolerance))
      detail::fail("matrix", "must be orthonormal: max|MᵀM − I| = " + detail::toText(orth) + " exceeds tolerance " +
                                 detail::toText(tolerance));
    const Scalar det = m.determinant();
    if (!(det > Scalar(0)))
      detail::fail("matrix", "must have determinant +1 (a rotation, not a reflection), got " + detail::toText(det));
    // Nearest rotation in the Frobenius norm: the rotation part of m.
    return fromCosSin((m(0, 0) + m(1, 1)) / 2, (m(1, 0) - m(0, 1)) / 2);
  }

  /// Exponential map so(2) → SO(2).
  static SO2 exp(Scalar angle) noexcept { return SO2(angle); }

  /// hat: ℝ → so(2).
  static Matrix hat(Scalar w) noexcept {
    Matrix m;
    m << Scalar(0), -w, w, Scalar(0);
    return m;
  }

  /// vee: so(2) → ℝ, the inverse of hat. Takes the skew part, so vee(M) = (M10 − M01)/2.
  static Scalar vee(const Matrix& m) noexcept { return (m(1, 0) - m(0, 1)) / 2; }

  /// Logarithm, in (−π, π].
  Scalar log() const noexcept {
    const Scalar angle = std::atan2(s_, c_);
    // atan2(−0, −1) = −π; the principal value here is +π.
    return angle == -detail::pi<Scalar>() ? detail::pi<Scalar>() : angle;
  }
  Scalar angle() const noexcept { return log(); }

  Scalar cos() const noexcept { return c_; }
  Scalar sin() const noexcept { return s_; }

  Matrix matrix() const noexcept {
    Matrix m;
    m << c_, -s_, s_, c_;
    return m;
  }

  /// R e1, the first column.
  Vector forward() const noexcept { return Vector(c_, s_); }
  /// R e2, the second column.
  Vector left() const noexcept { return Vector(-s_, c_); }

  SO2 inverse() const noexcept { return SO2(c_, -s_, RawTag{}); }

  /// Group composition. The product is pulled back onto the unit circle by one Newton step of
  /// 1/‖z‖ (no square root), so repeated composition stays on the group to rounding.
  SO2 operator*(const SO2& other) const noexcept {
    const Scalar c = c_ * other.c_ - s_ * other.s_;
    const Scalar s = s_ * other.c_ + c_ * other.s_;
    const Scalar k = (Scalar(3) - (c * c + s * s)) / Scalar(2);
    return SO2(k * c, k * s, RawTag{});
  }
  SO2& operator*=(const SO2& other) noexcept { return *this = *this * other; }

  /// Action on a vector: R x.
  Vector operator*(const Vector& x) const noexcept { return Vector(c_ * x.x() - s_ * x.y(), s_ * x.x() + c_ * x.y()); }
  Vector act(const Vector& x) const noexcept { return *this * x; }

  /// R exp(hat(w)): a right increment, as in Ṙ = R hat(r). The increments of an integrator
  /// step are small: below |w| = 0.01 cos w and sin w come from their series to w⁶ and w⁷
  /// (the first term left out is below w⁸/8! < 3e-21), with no call to cos or sin.
  SO2 plus(Scalar w) const noexcept {
    if (std::abs(w) < Scalar(0.01)) {
      const Scalar w2 = w * w;
      const Scalar c = Scalar(1) + w2 * (Scalar(-0.5) + w2 * (Scalar(1.0 / 24) + w2 * Scalar(-1.0 / 720)));
      const Scalar s = w * (Scalar(1) + w2 * (Scalar(-1.0 / 6) + w2 * (Scalar(1.0 / 120) + w2 * Scalar(-1.0 / 5040))));
      return *this * SO2(c, s, RawTag{});
    }
    return *this * SO2(w);
  }
  /// R turned by half a turn, −R (both entries negated: exact).
  SO2 halfTurn() const noexcept { return SO2(-c_, -s_, RawTag{}); }
  /// log(other⁻¹ R), in (−π, π]: the angle from other to this.
  Scalar minus(const SO2& other) const noexcept { return (other.inverse() * *this).log(); }

  /// Rescales (c, s) to unit norm exactly (a square root; composition does not need it).
  SO2& normalize() noexcept {
    const Scalar norm = std::hypot(c_, s_);
    c_ /= norm;
    s_ /= norm;
    return *this;
  }

  /// ‖(c, s)‖ − 1: how far the stored pair is from the group.
  Scalar normError() const noexcept { return std::hypot(c_, s_) - Scalar(1); }

  /// True when the angle between the two rotations is at most tolerance (radians).
  bool isApprox(const SO2& other, Scalar tolerance = defaultTolerance<Scalar>()) const noexcept {
    return std::abs(minus(other)) <= tolerance;
  }

  template <class Other>
  SO2<Other> cast() const noexcept {
    return SO2<Other>::fromCosSinUnchecked(Other(c_), Other(s_));
  }

  /// (c, s) taken as given: for callers that already hold a unit pair. No check.
  static SO2 fromCosSinUnchecked(Scalar c, Scalar s) noexcept { return SO2(c, s, RawTag{}); }

 private:
  struct RawTag {};
  SO2(Scalar c, Scalar s, RawTag) noexcept : c_(c), s_(s) {}

  Scalar c_;
  Scalar s_;
};

using SO2d = SO2<double>;
using SO2f = SO2<float>;

}  // namespace unicycle
