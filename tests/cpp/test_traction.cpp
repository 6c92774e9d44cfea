// Traction monitoring (controller/traction.hpp, docs/real-robots.md "Traction"): a robot whose
// wheels spin is told within a fraction of a second, its estimates held and its yaw rate
// limited until it moves as asked again, then handed back to the law along a ramp; noise and
// the disturbances the estimator models never trip it.
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace unicycle::test {
namespace {

struct SpinRun {
  std::optional<double> lost_at, regained_at;
  int lost_samples = 0;
  bool estimates_moved_while_lost = false;
  bool yaw_rate_beyond_bound = false;  ///< |r| above recovery_yaw_rate while lost
  bool ramp_exceeded = false;          ///< |r| above the release ramp after regaining
  bool flag_and_status_disagree = false;
  std::optional<double> both_ways_at, handed_back_at;  ///< backing out began, and ended
  double handed_back_distance = 0;                     ///< from the reference then [m]
  bool lost_when_handed_back = false;
};

/// A line at 0.3 m/s; over [spin, spin + length) the wheels spin: the robot moves at `delivered`
/// of the commanded speed and does not turn.
SpinRun spinOnALine(const ControllerConfigd& base, double spin, double length, double end, double delivered = 0.2) {
  ControllerConfigd config = base;
  config.limits.max_speed = 0.5;
  config.limits.max_yaw_rate = 2.0;
  Controllerd controller(config);
  const auto line = references::line<double>(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.3, 0), 100);
  controller.reset(Eigen::Vector2d(0, 0.05), SO2d(0.2));
  const Unicycled plant(Disturbanced::none());
  Pose<double> pose{Eigen::Vector2d(0, 0.05), SO2d(0.2)};
  SpinRun run;
  DisturbanceEstimate<double> held;
  for (int k = 0; k * 0.01 < end; ++k) {
    const double t = k * 0.01;
    const auto out = controller.step(t, pose.position, pose.heading, line);
    EXPECT_FALSE(isFault(out.status)) << t;
    run.flag_and_status_disagree |= out.traction_lost != (out.status == Status::kTractionLost);
    if (out.traction_lost) {
      if (!run.lost_at) {
        run.lost_at = t;
        held = controller.estimate();
      }
      ++run.lost_samples;
      run.estimates_moved_while_lost |= controller.estimate().drift != held.drift ||
                                        controller.estimate().body_slip != held.body_slip ||
                                        controller.estimate().yaw_bias != held.yaw_bias;
      run.yaw_rate_beyond_bound |= std::abs(out.command.yaw_rate) > config.traction.recovery_yaw_rate;
    } else if (run.lost_at) {
      if (!run.regained_at) run.regained_at = t;
      const double ramp =
          config.traction.recovery_yaw_rate + config.traction.release_rate * (t - *run.regained_at + 0.01);
      run.ramp_exceeded |= std::abs(out.command.yaw_rate) > ramp + 1e-12;
    }
    const bool both_ways = controller.snapshot().traction.both_ways;
    if (both_ways && !run.both_ways_at) run.both_ways_at = t;
    if (run.both_ways_at && !both_ways && !run.handed_back_at) {
      run.handed_back_at = t;
      run.handed_back_distance = (line.evaluate(t).position - pose.position).norm();
      run.lost_when_handed_back = out.traction_lost;
    }
    const bool spinning = t >= spin && t < spin + length;
    const double v = spinning ? delivered * out.command.speed : out.command.speed;
    const double r = spinning ? 0.0 : out.command.yaw_rate;
    pose = plant.exactStep(pose, v, r, 0.01, t);
  }
  return run;
}

TEST(Traction, AWheelSpinningIsToldHeldAndHandedBackAlongARamp) {
  const SpinRun run = spinOnALine(ControllerConfigd(), 6, 3, 15);
  ASSERT_TRUE(run.lost_at.has_value());
  ASSERT_TRUE(run.regained_at.has_value());
  // Told within a second of the spin starting (0.24 m/s missing: the bound of 0.08 m/s plus a
  // quarter of the 0.3 m/s commanded is crossed after about τ_t ln 3), never before it.
  EXPECT_GE(*run.lost_at, 6.0);
  EXPECT_LE(*run.lost_at, 7.0);
  // Regained once the residual has been below half its bound for clear_time after the spin.
  EXPECT_GE(*run.regained_at, 9.0 + 0.5);
  EXPECT_LE(*run.regained_at, 9.0 + 3.0);
  EXPECT_FALSE(run.estimates_moved_while_lost);
  EXPECT_FALSE(run.yaw_rate_beyond_bound);
  EXPECT_FALSE(run.ramp_exceeded);
  EXPECT_FALSE(run.flag_and_status_disagree);
  // Lost once, for one stretch: no chatter at the edges (hysteresis).
  EXPECT_NEAR(run.lost_samples * 0.01, *run.regained_at - *run.lost_at, 1e-9);
}

// Lost for longer than back_out_after (3 s), the geometric law runs either way until traction has
// been back for 2 s (here, the reference 1.8 m ahead) or the robot is within stop_tolerance of
// the reference; then the direction of travel again.
TEST(Traction, LostLongTheLawMayBackOutAndHandsBackNearTheReference) {
  ControllerConfigd config;
  const SpinRun run = spinOnALine(config, 6, 8, 40, 0.0);  // held still for 8 s
  ASSERT_TRUE(run.lost_at && run.both_ways_at && run.handed_back_at);
  EXPECT_NEAR(*run.both_ways_at - *run.lost_at, config.traction.back_out_after, 0.02);
  ASSERT_TRUE(run.regained_at.has_value());
  EXPECT_GT(*run.regained_at, 14.0);
  EXPECT_NEAR(*run.handed_back_at - *run.regained_at, 2.0, 0.015);
  EXPECT_FALSE(run.lost_when_handed_back);
  EXPECT_GT(run.handed_back_distance, config.stop_tolerance);
  // Never, with back_out_after at +∞.
  config.traction.back_out_after = std::numeric_limits<double>::infinity();
  const auto line = references::line<double>(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.3, 0), 100);
  Controllerd never(config);
  never.reset(Eigen::Vector2d(0, 0), SO2d(0));
  for (int k = 0; k < 1200; ++k) never.step(k * 0.01, Eigen::Vector2d(0, 0), SO2d(0), line);
  EXPECT_TRUE(never.snapshot().traction.lost);
  EXPECT_FALSE(never.snapshot().traction.both_ways);
}

TEST(Traction, OffItIsNeverReported) {
  ControllerConfigd config;
  config.traction = TractionMonitoringd::off();
  const SpinRun run = spinOnALine(config, 6, 3, 15);
  EXPECT_FALSE(run.lost_at.has_value());
}

// The study's noise (5 mm, 0.01 rad per sample) and its disturbances the estimator models (the
// paper's slip, a constant drift, a servo pair 5 % short with a 50 ms lag, a wheel 3 % large), on
// a circle and from a 60° heading error, under the limits and the input delay of its `real`
// condition: never a trip.
TEST(Traction, NoiseAndModelledDisturbancesNeverTripIt) {
  ActuatorErrorsd servo;
  servo.track_scale = 1.0 / 0.95;
  servo.wheel_lag = 0.05;
  ActuatorErrorsd wheel;
  wheel.right_radius_scale = 1.03;
  const Disturbanced disturbances[] = {Disturbanced::none(), Disturbanced::paper(),
                                       Disturbanced::constant(Eigen::Vector2d(0.03, -0.02)),
                                       Disturbanced::actuatorsOnly(servo), Disturbanced::actuatorsOnly(wheel)};
  for (const auto& disturbance : disturbances) {
    SampledSimulationConfigd c;
    c.controller.limits.max_speed = 0.5;
    c.controller.limits.max_yaw_rate = 1.0;
    c.controller.limits.max_acceleration = 1.0;
    c.controller.limits.max_yaw_acceleration = 3.0;
    c.controller.input_delay = 1;
    c.disturbance = disturbance;
    c.initial_pose = Pose<double>{Eigen::Vector2d(1.0, -0.3), SO2d(M_PI / 3)};
    c.duration = 40;
    c.position_noise = 0.005;
    c.heading_noise = 0.01;
    const auto log = SampledSimulationd(c).run(Circled(Eigen::Vector2d::Zero(), 1.5, 0.2));
    EXPECT_EQ((log.status.array() == static_cast<int>(Status::kTractionLost)).count(), 0);
  }
}

/// The message of the std::invalid_argument f throws ("" if none).
template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

TEST(Traction, BadSettingsAreRefusedByName) {
  ControllerConfigd config;
  config.traction.filter_time = 0.001;  // below the period
  EXPECT_EQ(config.validate().fieldName(), "traction.filter_time");
  EXPECT_NE(messageOf([&] { Controllerd{config}; }).find("traction.filter_time"), std::string::npos);
  config = ControllerConfigd();
  config.traction.speed_threshold = -1;
  EXPECT_EQ(config.validate().fieldName(), "traction.speed_threshold");
  config = ControllerConfigd();
  config.traction.recovery_yaw_rate = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(config.validate().fieldName(), "traction.recovery_yaw_rate");
  config = ControllerConfigd();
  config.traction.recovery_yaw_rate = std::numeric_limits<double>::infinity();  // none
  EXPECT_FALSE(config.validate());
  // A snapshot with a residual that is not finite is refused and changes nothing.
  Controllerd controller{ControllerConfigd()};
  auto s = controller.snapshot();
  s.traction.residual.x() = std::numeric_limits<double>::infinity();
  EXPECT_NE(messageOf([&] { controller.restore(s); }).find("traction_residual"), std::string::npos);
  EXPECT_EQ(controller.snapshot().traction.residual, Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace unicycle::test
