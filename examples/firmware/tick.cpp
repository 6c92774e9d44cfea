// The Controller as a motor-control firmware runs it: the default configuration in float,
// built once at start-up, then one command per SysTick interrupt at 100 Hz along the paper's
// square. The pose comes from the block the odometry writes, the command goes to the block the
// wheel servos read; a fault status or a problem in the configuration stops the wheels. Built
// with the options of a board's firmware (no semihosting, -Os), its size is the flash and RAM
// the library costs (scripts/firmware.sh, docs/performance.md "On a microcontroller").
#include <unicycle/controller.hpp>
#include <unicycle/references.hpp>

#include <cstdint>

namespace {

constexpr std::uint32_t kCoreClock = 25000000;  ///< the MPS2's Cortex-M4 clock [Hz]
constexpr std::uint32_t kRate = 100;            ///< ControllerConfig's default period, 0.01 s [Hz]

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
std::uint32_t period_count = 0;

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
  const unicycle::Time t = double(period_count++) / kRate;
  const auto result = controller->command(t, position, heading, *square);
  if (unicycle::isFault(result.status)) return stopWheels(static_cast<std::uint32_t>(result.status));
  command_out.speed = result.command.speed;
  command_out.yaw_rate = result.command.yaw_rate;
  command_out.status = static_cast<std::uint32_t>(result.status);
}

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
  // SysTick (ARMv7-M): reload for kRate on the core clock, interrupt on, counter on.
  *reinterpret_cast<volatile std::uint32_t*>(0xE000E014) = kCoreClock / kRate - 1;
  *reinterpret_cast<volatile std::uint32_t*>(0xE000E018) = 0;
  *reinterpret_cast<volatile std::uint32_t*>(0xE000E010) = 0x7;
  for (;;) __asm__ volatile("wfi");
}
