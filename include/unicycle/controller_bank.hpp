// Many robots per call: a bank of N Controllers with one configuration, stepped from arrays of
// poses to arrays of commands and statuses. For fleet simulators and learning environments that
// hold their robots in arrays: one call per period for the whole fleet, no per-robot dispatch.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/so2.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace unicycle {

/// N Controllers that share a configuration (validated once) and are stepped together. Robot i
/// is exactly the Controller it would be alone: same state, same commands, bit for bit.
template <class Scalar_>
class ControllerBank {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using Config = ControllerConfig<Scalar>;

  /// Throws InvalidArgument for an invalid configuration or more than kMaxRobots robots.
  ControllerBank(const Config& config, std::size_t robots)
      : controllers_((checkRobots(robots), robots), Controller<Scalar>(config)) {}

  static constexpr std::size_t kMaxRobots = std::size_t(1) << 24;

  std::size_t size() const noexcept { return controllers_.size(); }
  const Config& config() const noexcept { return controllers_.front().config(); }
  Controller<Scalar>& operator[](std::size_t i) noexcept { return controllers_[i]; }
  const Controller<Scalar>& operator[](std::size_t i) const noexcept { return controllers_[i]; }

  /// Starts robot i from a measured pose (throws as Controller::reset, changing nothing).
  void reset(std::size_t i, const Vector& position, const SO2<Scalar>& heading) {
    controllers_.at(i).reset(position, heading);
  }

  /// One period for every robot: positions[i], headings[i] (angles) in; commands[i] and
  /// statuses[i] out, each robot on the same reference at time t (a shared reference: a
  /// formation offset belongs in the reference a robot is given). Never throws or allocates.
  template <class Ref>
  void step(Time t, const Vector* positions, const Scalar* headings, const Ref& reference, Command<Scalar>* commands,
            Status* statuses) noexcept {
    // Once for all robots on schedule; a robot whose reference waits evaluates its own time.
    const ReferenceState<Scalar> state = reference.evaluate(t, Side::kRight);
    const EvaluatedAt<Ref, Scalar> shared{reference, t, state};
    for (std::size_t i = 0; i < controllers_.size(); ++i) {
      const StepResult<Scalar> out = controllers_[i].command(t, positions[i], SO2<Scalar>(headings[i]), shared);
      commands[i] = out.command;
      statuses[i] = out.status;
    }
  }

  /// The same with a reference per robot: references[i] for robot i.
  template <class Ref>
  void stepEach(Time t, const Vector* positions, const Scalar* headings, const Ref* references,
                Command<Scalar>* commands, Status* statuses) noexcept {
    for (std::size_t i = 0; i < controllers_.size(); ++i) {
      const StepResult<Scalar> out = controllers_[i].command(t, positions[i], SO2<Scalar>(headings[i]), references[i]);
      commands[i] = out.command;
      statuses[i] = out.status;
    }
  }

  /// Robot i's clock stopped and started again (Controller::pause, resume); throws
  /// InvalidArgument naming `robot` when i is not a robot of the bank.
  void pause(std::size_t i) { robot(i).pause(); }
  void resume(std::size_t i) { robot(i).resume(); }

 private:
  Controller<Scalar>& robot(std::size_t i) {
    if (i >= controllers_.size())
      detail::fail("robot", "must be in [0, " + std::to_string(controllers_.size()) + "), got " + std::to_string(i));
    return controllers_[i];
  }

  static void checkRobots(std::size_t robots) {
    if (robots < 1 || robots > kMaxRobots)
      detail::fail("robots", "must be in [1, " + std::to_string(kMaxRobots) + "], got " + std::to_string(robots));
  }

  std::vector<Controller<Scalar>> controllers_;
};

using ControllerBankd = ControllerBank<double>;
using ControllerBankf = ControllerBank<float>;

}  // namespace unicycle
