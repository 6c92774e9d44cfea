// Which heading equilibria a law stabilises (HeadingMode), and when the tracker holds a given
// heading instead of its own (HeadingHold).
#pragma once

namespace unicycle {

/// Which heading equilibria the law stabilises.
enum class HeadingMode : int {
  /// The paper's law (11): θ̃ = 0 and θ̃ = π both stable; the robot may track driving backwards.
  kBidirectional = 0,
  /// Never v < 0; θ̃ = 0 the only stable heading equilibrium (θ̃ = π repels): v = max(0, uᵀ R e1),
  /// r = eq. (11) for |θ̃| ≤ 65.9° (tr(R̃) ≥ 2/√6), the peak of its feedback k_r √5/10 beyond, so that
  /// |θ̃'| never falls as |θ̃| grows (docs/design-notes.md, "The forward-only law").
  kForwardOnly = 1,
  /// Never v > 0: the forward-only law run on the robot turned half a turn (R → −R, v → −v,
  /// the same r; the body slip estimate ĉ → −ĉ and b̂1 → −b̂1 in that frame). θ̃ = π is the
  /// only stable heading equilibrium: the robot tracks driving backwards.
  kBackwardOnly = 2,
  /// The Controller's mode (not a tracker's): forward-only or backward-only as the direction of
  /// travel says. The direction is chosen once, forward unless the reference says backward, and
  /// changes only when the reference says so or reverses (ControllerConfig::reversal_angle).
  kDirectionOfTravel = 3,
};

/// When the tracker holds the given heading instead of R_d = u/‖u‖.
enum class HeadingHold : int {
  /// Only where R_d is undefined (‖u‖ below the minimum speed): status kDegenerateReference.
  kWhenDegenerate = 0,
  /// Whatever ‖u‖ (a controller at a stop): status kStopped.
  kAlways = 1,
  /// As kAlways, and the one-way modes drive along the held heading both ways, v = uᵀ R e1
  /// (a Controller's stop in the direction of travel). A stop holds a position: clamped to one
  /// way, v = max(uᵀ R e1, 0), zero-mean measurement noise would ratchet the robot forwards past
  /// the stop, where it could not come back. The heading feedback stays the one-way law's, so
  /// a turn in place towards the next move still turns the shorter way at any angle.
  kAlwaysBothWays = 2,
};

}  // namespace unicycle
