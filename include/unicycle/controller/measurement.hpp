// The Controller's first stage: a measured pose and a reference state accepted, or the status
// that names what is wrong with them (the per-step rule, docs/design-notes.md).
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

namespace unicycle::controller {

template <class Scalar>
struct Measurement {
  using Vector = Vector2<Scalar>;

  /// |‖(c, s)‖ − 1| ≤ tol, tested on the squared norm (no square root): ‖·‖² ∈ [(1−tol)², (1+tol)²].
  static bool isRotation(const SO2<Scalar>& heading, Scalar tol) noexcept {
    const Scalar n2 = heading.cos() * heading.cos() + heading.sin() * heading.sin();
    return n2 >= (1 - tol) * (1 - tol) && n2 <= (1 + tol) * (1 + tol);
  }

  /// kOk for a pose and reference in range with rotations for headings, else kNonFiniteInput,
  /// kInvalidHeading or kOutOfRange. In range and a rotation imply finite, so the accepted path
  /// tests once.
  UNICYCLE_HOT_INLINE static Status check(const Vector& position, const SO2<Scalar>& heading,
                                          const ReferenceState<Scalar>& reference, Scalar tol) noexcept {
    if (detail::allInRange<Scalar>({position.x(), position.y(), reference.position.x(), reference.position.y(),
                                    reference.velocity.x(), reference.velocity.y(), reference.acceleration.x(),
                                    reference.acceleration.y(), reference.yaw_rate}) &&
        isRotation(heading, tol) && (!reference.has_heading || isRotation(reference.heading, tol)))
      return Status::kOk;
    if (!detail::allFiniteScalars<Scalar>(
            {position.x(), position.y(), heading.cos(), heading.sin(), reference.position.x(), reference.position.y(),
             reference.velocity.x(), reference.velocity.y(), reference.acceleration.x(), reference.acceleration.y(),
             reference.yaw_rate, reference.heading.cos(), reference.heading.sin()}))
      return Status::kNonFiniteInput;
    if (!isRotation(heading, tol) || !isRotation(reference.heading, tol)) return Status::kInvalidHeading;
    return Status::kOutOfRange;
  }
};

}  // namespace unicycle::controller
