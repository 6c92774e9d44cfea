// Stage 2 of a period: the estimates proposed from the pose and the command in effect over the
// last period, by the paper's estimator (estimator.hpp) or the one beyond it
// (extended_estimator.hpp). A proposal is taken only at the commit.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/delay_line.hpp"
#include "unicycle/controller/state.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/estimator.hpp"
#include "unicycle/extended_estimator.hpp"
#include "unicycle/so2.hpp"

namespace unicycle::controller {

/// The proposal into `estimate` (the paper's; kExtended false) or `proposal` and `components`
/// (the extended one). Held, or after a fault, the pose only re-anchors and the estimates stay.
/// False when out of range: nothing was changed.
template <bool kExtended, class Scalar>
UNICYCLE_HOT_INLINE bool proposeEstimates(const SampledIIEstimator<Scalar>& estimator,
                                          const SampledExtendedEstimator<Scalar>& extended,
                                          const ControllerMemory<Scalar>& memory, const Vector2<Scalar>& position,
                                          const SO2<Scalar>& heading, bool held,
                                          typename SampledIIEstimator<Scalar>::State& estimate,
                                          typename SampledExtendedEstimator<Scalar>::Snapshot& proposal,
                                          DisturbanceEstimate<Scalar>& components) noexcept {
  const Command<Scalar>& applied = DelayLine<Scalar>::inEffect(memory);
  if constexpr (kExtended) {
    if (extended.propose(position, heading, applied.speed, applied.yaw_rate, held || !memory.anchored, proposal) !=
        Status::kOk)
      return false;
    components = extended.estimate(proposal);
  } else if (memory.anchored && !held &&
             estimator.propose(position, applied.speed, applied.yaw_rate, estimate) != Status::kOk) {
    return false;
  }
  return true;
}

}  // namespace unicycle::controller
