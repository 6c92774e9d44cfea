// Progress regulation (controller/progress.hpp, docs/concepts/progress.md): the reference waits
// for a robot held still and rejoins along the path, on schedule it is the clock bit for bit,
// and the rejected call changes nothing.
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace unicycle::test {
namespace {

/// The paper's square as a path (the Python square_path): 4.5 m sides, corners turned within
/// 5 cm, timed at 0.15 m/s, 0.1 m/s², 0.05 m/s² centripetal.
Trajectoryd squarePath() {
  const std::vector<Eigen::Vector2d> corners = {{0, 0}, {4.5, 0}, {4.5, 4.5}, {0, 4.5}, {0, 0}};
  TrajectoryConstraintsd c;
  c.max_speed = 0.15;
  c.max_acceleration = c.max_deceleration = 0.1;
  c.max_centripetal_acceleration = 0.05;
  return Trajectoryd(roundCorners<double>(corners, 0.05).poses, c);
}

/// The distance from x to the polyline through the path's samples (0.1 s apart: the chords of
/// the square path's corner arcs are within 0.3 mm of them).
double distanceToPath(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& x) {
  double best = INFINITY;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d d = path[i] - path[i - 1];
    const double s = std::clamp(d.dot(x - path[i - 1]) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (path[i - 1] + s * d - x).squaredNorm());
  }
  return std::sqrt(best);
}

struct StopRun {
  double worst_distance = 0;  ///< from the path, from the stop on [m]
  double largest_speed = 0;   ///< |v| commanded
  double largest_yaw_rate = 0;
  double final_lag = 0;  ///< t − τ at the end [s]
  double largest_lag = 0;
};

/// The robot on the square path at 100 Hz from its start, limits 0.5 m/s and 2 rad/s, its wheels
/// held still over [stop, stop + length) (the Controller told with pause() when `known`), to
/// `end`.
StopRun stopOnTheSquarePath(const ControllerConfigd& base, double stop, double length, bool known, double end) {
  const Trajectoryd trajectory = squarePath();
  const auto reference = trajectory.reference();
  std::vector<Eigen::Vector2d> path;
  for (double t = 0; t < trajectory.duration(); t += 0.1) path.push_back(reference.evaluate(t).position);
  ControllerConfigd config = base;
  config.limits.max_speed = 0.5;
  config.limits.max_yaw_rate = 2.0;
  Controllerd controller(config);
  controller.reset(Eigen::Vector2d::Zero(), SO2d(0));
  const Unicycled plant(Disturbanced::none());
  Pose<double> pose{Eigen::Vector2d::Zero(), SO2d(0)};
  StopRun run;
  for (int k = 0; k * 0.01 < end; ++k) {
    const double t = k * 0.01;
    const bool held = t >= stop && t < stop + length;
    if (known && held != controller.paused()) held ? controller.pause() : controller.resume();
    const auto out = controller.step(t, pose.position, pose.heading, reference);
    EXPECT_FALSE(isFault(out.status)) << t;
    run.largest_speed = std::max(run.largest_speed, std::abs(out.command.speed));
    run.largest_yaw_rate = std::max(run.largest_yaw_rate, std::abs(out.command.yaw_rate));
    run.largest_lag = std::max(run.largest_lag, out.lag);
    run.final_lag = out.lag;
    if (!held) pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, 0.01, t);
    if (t >= stop && k % 20 == 0)
      run.worst_distance = std::max(run.worst_distance, distanceToPath(path, pose.position));
  }
  return run;
}

// 6 s held still at t = 20 s. On the clock, with nothing to tell it the robot is held, the
// estimates learn the robot that does not move and throw it off the path when it is released;
// the reference that waits keeps it on the path, told of the stop or not, within the limits,
// and the clock catches up.
TEST(Progress, AfterAStopTheRobotRejoinsAlongThePath) {
  ControllerConfigd clock;
  clock.progress = ProgressRegulationd::off();
  clock.traction = TractionMonitoringd::off();
  const StopRun chased = stopOnTheSquarePath(clock, 20, 6, false, 60);
  EXPECT_GT(chased.worst_distance, 0.05);
  // Traction monitoring reads the held robot as lost traction (within 1.5 s at 0.15 m/s) and
  // holds the estimates: on the clock too the robot stays within 3 cm of the path (2.6 cm).
  clock.traction = TractionMonitoringd();
  EXPECT_LT(stopOnTheSquarePath(clock, 20, 6, false, 60).worst_distance, 0.03);
  for (const bool known : {true, false}) {
    SCOPED_TRACE(known);
    ControllerConfigd config;
    config.progress.stall_detection = !known;  // not told: found by the stall detector
    const StopRun waited = stopOnTheSquarePath(config, 20, 6, known, 70);
    // Told of the stop, the robot keeps within 2 mm of the path (0.3 mm). Not told, the stall
    // detector makes the reference wait and slows the commands below traction monitoring's
    // threshold, so the estimates learn the robot that does not move and throw it when it is
    // released: nearer than on the clock without monitoring (4.6 cm against 9.0 cm).
    EXPECT_LT(waited.worst_distance, known ? 0.002 : chased.worst_distance) << waited.worst_distance;
    EXPECT_LE(waited.largest_speed, 0.5);
    EXPECT_LE(waited.largest_yaw_rate, 2.0);
    EXPECT_GT(waited.largest_lag, 5.5);  // the reference waited
    EXPECT_EQ(waited.final_lag, 0.0);    // and caught up, exactly
  }
}

// Started on the reference and never behind, the regulated Controller is the clock's bit for bit.
TEST(Progress, OnScheduleItIsTheClockBitForBit) {
  const auto reference = squarePath().reference();
  ControllerConfigd off;
  off.progress = ProgressRegulationd::off();
  Controllerd regulated{ControllerConfigd()}, clock{off};
  regulated.reset(Eigen::Vector2d::Zero(), SO2d(0));
  clock.reset(Eigen::Vector2d::Zero(), SO2d(0));
  const Unicycled plant(Disturbanced::paper());
  Pose<double> pose{Eigen::Vector2d::Zero(), SO2d(0)};
  for (int k = 0; k < 4000; ++k) {
    const double t = k * 0.01;
    const auto a = regulated.step(t, pose.position, pose.heading, reference);
    const auto b = clock.step(t, pose.position, pose.heading, reference);
    ASSERT_EQ(a.command.speed, b.command.speed) << t;
    ASSERT_EQ(a.command.yaw_rate, b.command.yaw_rate) << t;
    ASSERT_EQ(a.reference_time, t);
    ASSERT_EQ(a.lag, 0.0);
    pose = plant.exactStep(pose, a.command.speed, a.command.yaw_rate, 0.01, t);
  }
}

// Paused, the reference stays where it was and every estimate is held; resumed, the clock's rate
// rises at the catch-up rate and τ meets the caller's clock again.
TEST(Progress, APauseHoldsTheReferenceAndTheEstimates) {
  const auto reference = squarePath().reference();
  Controllerd controller{ControllerConfigd()};
  controller.reset(Eigen::Vector2d::Zero(), SO2d(0));
  const Unicycled plant(Disturbanced::constant(Eigen::Vector2d(0.02, 0.01)));
  Pose<double> pose{Eigen::Vector2d::Zero(), SO2d(0)};
  double t = 0;
  for (; t < 10; t += 0.01) {
    const auto out = controller.step(t, pose.position, pose.heading, reference);
    pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, 0.01, t);
  }
  controller.pause();
  const auto before = controller.estimate();
  const auto first = controller.step(t, pose.position, pose.heading, reference);
  double last_rate_time = first.reference_time;
  for (int k = 0; k < 300; ++k) {
    t += 0.01;
    const auto out = controller.step(t, pose.position, pose.heading, reference);
    EXPECT_EQ(out.reference_time, last_rate_time);  // the clock stands still
  }
  EXPECT_EQ(controller.estimate().drift, before.drift);
  EXPECT_EQ(controller.estimate().body_slip, before.body_slip);
  controller.resume();
  double previous = last_rate_time, previous_rate = 0, largest_rise = 0;
  for (int k = 0; k < 6000; ++k) {
    t += 0.01;
    const auto out = controller.step(t, pose.position, pose.heading, reference);
    const double rate = (out.reference_time - previous) / 0.01;
    if (k > 0) largest_rise = std::max(largest_rise, (rate - previous_rate) / 0.01);
    previous = out.reference_time;
    previous_rate = rate;
    pose = plant.exactStep(pose, out.command.speed, out.command.yaw_rate, 0.01, t);
  }
  EXPECT_LE(largest_rise, ControllerConfigd().progress.catch_up_rate * (1 + 1e-6));
  EXPECT_EQ(previous, t);  // caught up
}

// Invalid settings name the field and the bound; a snapshot carries τ, ρ and the pause, and one
// whose τ is ahead of its last time is refused with nothing changed.
TEST(Progress, SettingsAndSnapshotsAreChecked) {
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ControllerConfigd c;
  c.progress.tolerance = 0;
  EXPECT_EQ(c.validate().fieldName(), "progress.tolerance");
  EXPECT_NE(message([&] { Controllerd{c}; }).find("progress.tolerance"), std::string::npos);
  c = ControllerConfigd();
  c.progress.catch_up_speed = -1;
  EXPECT_EQ(c.validate().fieldName(), "progress.catch_up_speed");
  c = ControllerConfigd();
  c.progress.catch_up_rate = 1000;
  EXPECT_EQ(c.validate().fieldName(), "progress.catch_up_rate");
  EXPECT_FALSE(ControllerConfigd::paper().progress.enabled);

  const auto reference = squarePath().reference();
  ControllerConfigd detecting;
  detecting.progress.stall_detection = true;
  Controllerd controller{detecting};
  controller.reset(Eigen::Vector2d(-0.5, 0), SO2d(0));  // behind and held: the reference waits
  for (int k = 0; k < 100; ++k) controller.step(k * 0.01, Eigen::Vector2d(-0.5, 0), SO2d(0), reference);
  controller.pause();
  auto s = controller.snapshot();
  EXPECT_LT(s.progress_time, s.last_time);
  EXPECT_TRUE(s.paused);
  Controllerd copy{detecting};
  copy.restore(s);
  EXPECT_EQ(copy.referenceTime(), controller.referenceTime());
  EXPECT_TRUE(copy.paused());
  auto bad = s;
  bad.progress_time = s.last_time + 1;
  EXPECT_NE(message([&] { copy.restore(bad); }).find("progress_time"), std::string::npos);
  EXPECT_EQ(copy.referenceTime(), controller.referenceTime());
  bad = s;
  bad.progress_rate = -1;
  EXPECT_NE(message([&] { copy.restore(bad); }).find("progress_rate"), std::string::npos);
}

// A bank steps each robot at its own reference time: one held still is waited for alone.
TEST(Progress, EachRobotOfABankHasItsOwnClock) {
  const auto reference = squarePath().reference();
  ControllerConfigd config;
  config.progress.stall_detection = true;
  ControllerBankd bank(config, 2);
  Controllerd alone{config};
  std::vector<Eigen::Vector2d> positions = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double headings[2] = {0, 0};
  bank.reset(0, positions[0], SO2d(0));
  bank.reset(1, positions[1], SO2d(0));
  alone.reset(positions[0], SO2d(0));
  const Unicycled plant(Disturbanced::none());
  Pose<double> pose{Eigen::Vector2d::Zero(), SO2d(0)};
  Command<double> commands[2];
  Status statuses[2];
  for (int k = 0; k < 1500; ++k) {
    const double t = k * 0.01;
    positions[0] = pose.position;
    headings[0] = pose.heading.angle();
    bank.step(t, positions.data(), headings, reference, commands, statuses);
    const auto out = alone.command(t, pose.position, pose.heading, reference);
    ASSERT_EQ(commands[0].speed, out.command.speed);
    pose = plant.exactStep(pose, commands[0].speed, commands[0].yaw_rate, 0.01, t);
  }
  EXPECT_EQ(bank[0].referenceTime(), 14.99);
  EXPECT_LT(bank[1].referenceTime(), 2.0);  // robot 1 never moved: its reference waits for it
}

}  // namespace
}  // namespace unicycle::test
