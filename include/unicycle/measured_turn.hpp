// The turn a robot made over one period, measured on SO(2) from the headings at its two ends: the
// angle Log(R_aᵀ R_b) and the arc integrals along it, without a division on the common path.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/so2.hpp"

#include <cmath>

namespace unicycle {

/// The turn from R_a to R_b: φ = Log(R_aᵀ R_b) in (−π, π], and sin(φ)/φ and (1 − cos φ)/φ,
/// the arc turned along per unit of time (arcIntegral's, from the measured sine and cosine).
template <class Scalar>
struct MeasuredTurn {
  Scalar angle;   ///< φ
  Scalar along;   ///< sin(φ)/φ
  Scalar across;  ///< (1 − cos φ)/φ
};

/// φ from s = sin φ, c = cos φ for |φ| ≥ 0.05: up to |φ| < 0.1, 2 atan(t) by its series in
/// t = s / (1 + c) < 0.05 (the first term left out, t¹²/13, is below 2e-17 relative);
/// std::atan2 beyond.
namespace detail {
template <class Scalar>
UNICYCLE_HOT_INLINE Scalar largerTurn(Scalar s, Scalar c) noexcept {
  if (c > 0) {
    const Scalar t = s / (1 + c);
    if (std::abs(t) < Scalar(0.05)) {
      const Scalar t2 = t * t;
      return 2 * t *
             (1 + t2 * (Scalar(-1.0 / 3) +
                        t2 * (Scalar(1.0 / 5) +
                              t2 * (Scalar(-1.0 / 7) + t2 * (Scalar(1.0 / 9) + t2 * Scalar(-1.0 / 11))))));
    }
  }
  return std::atan2(s, c);
}
}  // namespace detail

/// A turn of one period is small: for |s| < 0.05 (s = sin φ, |φ| < 0.05) φ = asin(s),
/// sin(φ)/φ = s/asin(s) and (1 − cos φ)/φ = (1 − √(1 − s²))/asin(s) by their series in s, which
/// need no division and do not wait for one another (the first terms left out, of s¹² and s¹³,
/// are below 3e-18 relative). Beyond, φ from largerTurn, and s/φ, (1 − c)/φ.
template <class Scalar>
UNICYCLE_HOT_INLINE MeasuredTurn<Scalar> measuredTurn(const SO2<Scalar>& a, const SO2<Scalar>& b) noexcept {
  const Scalar s = a.cos() * b.sin() - a.sin() * b.cos(), c = a.cos() * b.cos() + a.sin() * b.sin();
  if (c > 0 && std::abs(s) < Scalar(0.05)) {
    const Scalar s2 = s * s;
    MeasuredTurn<Scalar> t;
    t.angle = s * (1 + s2 * (Scalar(1.0 / 6) +
                             s2 * (Scalar(3.0 / 40) +
                                   s2 * (Scalar(5.0 / 112) + s2 * (Scalar(35.0 / 1152) + s2 * Scalar(63.0 / 2816))))));
    t.along =
        1 + s2 * (Scalar(-1.0 / 6) + s2 * (Scalar(-17.0 / 360) +
                                           s2 * (Scalar(-367.0 / 15120) + s2 * (Scalar(-27859.0 / 1814400) +
                                                                                s2 * Scalar(-1295803.0 / 119750400)))));
    t.across =
        s * (Scalar(0.5) + s2 * (Scalar(1.0 / 24) +
                                 s2 * (Scalar(13.0 / 720) +
                                       s2 * (Scalar(1283.0 / 120960) +
                                             s2 * (Scalar(26021.0 / 3628800) + s2 * Scalar(2519137.0 / 479001600))))));
    return t;
  }
  MeasuredTurn<Scalar> t;
  t.angle = detail::largerTurn(s, c);  // |φ| ≥ 0.05
  t.along = s / t.angle;
  t.across = (c > 0 ? s * s / (1 + c) : 1 - c) / t.angle;  // 1 − c without its cancellation
  return t;
}

}  // namespace unicycle
