// The Controller as a motor-control firmware runs it: the default configuration in float,
// built once at start-up, then one command per SysTick interrupt at 100 Hz along the paper's
// square. The pose comes from the block the odometry writes, the command goes to the block the
// wheel servos read; a fault status or a problem in the configuration stops the wheels. Built
// with the options of a board's firmware (no semihosting, -Os), its size is the flash and RAM
// the library costs (scripts/firmware.sh, docs/performance.md "On a microcontroller").
//
// With FIRMWARE_SIMULATED_ROBOT (tick_robot.elf, run in QEMU by the firmware's check) the robot
// is the plant with the paper's slip: main steps it over each period with the command the
// interrupt wrote, and after the square's 120 s prints the final error and the stack's
// high-water mark through semihosting.
#include <unicycle/controller.hpp>
#include <unicycle/references.hpp>

#include <cstdint>
#ifdef FIRMWARE_SIMULATED_ROBOT
#include <unicycle/plant.hpp>

#include <malloc.h>

#include <cstdio>
#include <cstdlib>

#include "stack_watermark.hpp"
#endif

namespace {

constexpr double kCoreClock = 25e6;  ///< the MPS2's Cortex-M4 clock [Hz]

/// What the odometry writes each period (the pose in the reference's frame).
struct PoseBlock {
  float x, y, cos_heading, sin_heading;
  std::uint32_t sequence;  ///< counted up at each write; 0: no pose yet
};
/// What the wheel servos read: the unicycle command, or a stop.
struct CommandBlock {
  float speed, yaw_rate;
  std::uint32_t status;  ///< unicycle::Status
};

volatile PoseBlock pose_in;
volatile CommandBlock command_out;

unicycle::Controller<float>* controller = nullptr;
const unicycle::PiecewisePolynomial<float>* square = nullptr;
volatile std::uint32_t period_count = 0;
float period = 0;  ///< the configuration's [s]

void stopWheels(std::uint32_t status) {
  command_out.speed = 0;
  command_out.yaw_rate = 0;
  command_out.status = status;
}

/// A configuration the library refuses: the wheels stay stopped (a board would also report it).
[[noreturn]] void refuse(const unicycle::Problem&) {
  stopWheels(static_cast<std::uint32_t>(unicycle::Status::kOutOfRange));
  for (;;) __asm__ volatile("wfi");
}

/// The heading the odometry wrote, or false for one that is not a rotation (not finite, or a
/// norm far from 1).
bool readHeading(unicycle::SO2<float>& heading) {
  const float c = pose_in.cos_heading, s = pose_in.sin_heading, norm2 = c * c + s * s;
  if (!(norm2 > 0.25f && norm2 < 4.0f)) return false;
  heading = unicycle::SO2<float>::fromCosSin(c, s);
  return true;
}

}  // namespace

extern "C" void SysTick_Handler() {
  const unicycle::Vector2<float> position(pose_in.x, pose_in.y);
  unicycle::SO2<float> heading;
  if (!readHeading(heading)) return stopWheels(static_cast<std::uint32_t>(unicycle::Status::kOutOfRange));
  const std::uint32_t k = period_count;
  period_count = k + 1;
  const unicycle::Time t = double(k) * double(period);
  const auto result = controller->command(t, position, heading, *square);
  if (unicycle::isFault(result.status)) return stopWheels(static_cast<std::uint32_t>(result.status));
  command_out.speed = result.command.speed;
  command_out.yaw_rate = result.command.yaw_rate;
  command_out.status = static_cast<std::uint32_t>(result.status);
}

#ifdef FIRMWARE_SIMULATED_ROBOT
namespace {

/// The robot of the check: the plant stepped by main after each interrupt (the command held over
/// the period, as square_loop.hpp's loop holds it). A static object, so that main's frame is the
/// board's; its constructor, before main, paints the stack for the high-water mark.
struct SimulatedRobot {
  static constexpr std::uint32_t kPeriods = 12000;  ///< the square's 120 s
  unicycle::Unicycle<float> plant{unicycle::Disturbance<float>::paper()};
  unicycle::Pose<float> pose{unicycle::Vector2<float>::Zero(), unicycle::SO2<float>(unicycle::detail::pi<float>() / 3)};
  std::uint32_t stepped = 0;

  SimulatedRobot() {
    firmware::paintStack();
    write();
  }
  void write() {
    pose_in.x = pose.position.x();
    pose_in.y = pose.position.y();
    pose_in.cos_heading = pose.heading.cos();
    pose_in.sin_heading = pose.heading.sin();
    pose_in.sequence = stepped + 1;
  }
  /// After an interrupt: the period it commanded, then at the end the report and the exit.
  [[gnu::noinline]] void afterInterrupt(const unicycle::PiecewisePolynomial<float>& reference) {
    if (period_count == stepped) return;
    const unicycle::Time t = double(stepped) * double(period);
    pose = plant.exactStep(pose, command_out.speed, command_out.yaw_rate, period, t);
    ++stepped;
    write();
    if (stepped < kPeriods) return;
    const float error = (pose.position - reference.evaluate(double(stepped) * double(period)).position).norm();
    const unsigned long stack = firmware::stackUsed(firmware::stackTop());
    const struct mallinfo heap = mallinfo();
    std::printf("tick: final_error_nm=%ld periods=%lu status=%lu stack_bytes=%lu heap_bytes=%lu\n", long(error * 1e9f),
                static_cast<unsigned long>(stepped), static_cast<unsigned long>(command_out.status), stack,
                static_cast<unsigned long>(heap.arena));
    std::exit(0);
  }
};

SimulatedRobot robot;

}  // namespace
#endif

int main() {
  unicycle::setProblemHandler(refuse);
  stopWheels(0);
  const auto reference = unicycle::references::square<float>();
  unicycle::Controller<float> tracker{unicycle::ControllerConfig<float>()};
  unicycle::SO2<float> heading;
  while (pose_in.sequence == 0 || !readHeading(heading)) {
  }
  tracker.reset(unicycle::Vector2<float>(pose_in.x, pose_in.y), heading);
  controller = &tracker;
  square = &reference;
  period = tracker.config().period;
  // SysTick (ARMv7-M): an interrupt every period of the core clock, counter on.
  *reinterpret_cast<volatile std::uint32_t*>(0xE000E014) = std::uint32_t(kCoreClock * double(period) + 0.5) - 1;
  *reinterpret_cast<volatile std::uint32_t*>(0xE000E018) = 0;
  *reinterpret_cast<volatile std::uint32_t*>(0xE000E010) = 0x7;
  for (;;) {
    __asm__ volatile("wfi");
#ifdef FIRMWARE_SIMULATED_ROBOT
    robot.afterInterrupt(reference);
#endif
  }
}
