// Two headings the Controller's stages share: the heading at which the robot moves along a given
// velocity under the estimated slip (headingAlong), and the rate of a velocity's direction.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/so2.hpp"

#include <cmath>

namespace unicycle::controller {

/// The heading R at which a robot driving one way (`sign` of v) moves along w (1/‖w‖ given) with
/// the body slip |v| R c and the speed scale k estimated: R (sign (1 + k) e1 + c) ∥ w, so
/// R = dir(w) dir(sign (1 + k) e1 + c)ᵀ; dir(sign w) without either estimate, bit for bit, and for
/// an estimate that leaves sign (1 + k) e1 + c near zero.
template <class Scalar>
SO2<Scalar> headingAlong(const Vector2<Scalar>& w, Scalar inverse_norm, const Vector2<Scalar>& slip, Scalar speed_scale,
                         Scalar sign) noexcept {
  const Scalar wx = w.x() * inverse_norm, wy = w.y() * inverse_norm;
  Scalar dx = sign * (1 + speed_scale) + slip.x(), dy = slip.y();
  if (!(dx * dx + dy * dy > Scalar(1e-6))) {
    dx = sign;
    dy = 0;
  }
  const Scalar inverse = Scalar(1) / std::sqrt(dx * dx + dy * dy);
  const Scalar cx = dx * inverse, cy = dy * inverse;
  return SO2<Scalar>::fromCosSinUnchecked(wx * cx + wy * cy, wy * cx - wx * cy);
}

/// The rate of the direction of w (w ≠ 0) as it changes at ẇ: (w × ẇ)/‖w‖².
template <class Scalar>
UNICYCLE_HOT_INLINE Scalar directionRate(const Vector2<Scalar>& w, const Vector2<Scalar>& w_dot) noexcept {
  return (w.x() * w_dot.y() - w.y() * w_dot.x()) / w.squaredNorm();
}

}  // namespace unicycle::controller
