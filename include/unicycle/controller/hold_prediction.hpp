// The prediction over the hold (ControllerConfig::predict_hold): the pose, the estimate and the
// reference carried to where the command computed now acts, the middle of its hold input_delay
// periods on. docs/design-notes.md, "The prediction over the hold".
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/config.hpp"
#include "unicycle/controller/delay_line.hpp"
#include "unicycle/controller/state.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

#include <cmath>

namespace unicycle::controller {

template <class Scalar>
struct HoldPrediction {
  using Vector = Vector2<Scalar>;

  /// The pose carried through the commands already sent (each as an arc at the estimated turn
  /// rate, with the estimated drift and body slip), the estimate's drift to the same instant, and
  /// the reference there by its Taylor series with the jerk from Ẍ_d's change over the last
  /// period. Not forced inline: the paper's path does not run it.
  static void lookAhead(const ControllerConfig<Scalar>& config, const ControllerMemory<Scalar>& m,
                        const DelayLine<Scalar>& line, const Vector& position, const SO2<Scalar>& heading,
                        const ReferenceState<Scalar>& reference, DisturbanceEstimate<Scalar>& estimate,
                        Vector& law_position, SO2<Scalar>& law_heading, ReferenceState<Scalar>& ahead) noexcept {
    law_position = position;
    law_heading = heading;
    Scalar lead = 0;  // from now [s]: input_delay + ½ periods at the end
    const auto advance = [&](const Command<Scalar>& c, Scalar duration) {
      const Scalar rate = estimate.turnRate(c.speed, c.yaw_rate);
      const ArcIntegral<Scalar> arc = arcIntegral(law_heading, rate, duration);
      law_position += c.speed * (1 + estimate.speed_scale) * arc.forward +
                      std::abs(c.speed) * (estimate.body_slip.x() * arc.forward + estimate.body_slip.y() * arc.left) +
                      duration * (estimate.drift + (lead + duration / 2) * estimate.drift_rate);
      law_heading = law_heading.plus(rate * duration);
      lead += duration;
    };
    for (int j = 1; j <= line.delay(); ++j) advance(line.comingIn(m, j), config.period);
    advance(line.lastSent(m), config.period / 2);
    estimate.drift += lead * estimate.drift_rate;
    ahead = reference;
    const Vector jerk = m.reference_acceleration_known
                            ? Vector((ahead.acceleration - m.reference_acceleration) / config.period)
                            : Vector::Zero();
    ahead.position += lead * (ahead.velocity + (lead / 2) * (ahead.acceleration + (lead / 3) * jerk));
    ahead.velocity += lead * (ahead.acceleration + (lead / 2) * jerk);
    ahead.acceleration += lead * jerk;
    if (ahead.has_heading) ahead.heading = ahead.heading.plus(lead * ahead.yaw_rate);
  }
};

}  // namespace unicycle::controller
