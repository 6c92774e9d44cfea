// The delay line of ControllerConfig::input_delay: the commands sent and not yet in effect, as a
// ring of input_delay + 1 slots in ControllerMemory (pipeline[head] is in effect now).
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/controller/state.hpp"
#include "unicycle/limits.hpp"

namespace unicycle::controller {

template <class Scalar>
class DelayLine {
 public:
  using Memory = ControllerMemory<Scalar>;

  explicit DelayLine(int delay) noexcept : delay_(delay) {}

  int delay() const noexcept { return delay_; }
  /// The command in effect over the period that just ended (the oldest of the line).
  static const Command<Scalar>& inEffect(const Memory& m) noexcept { return m.pipeline[m.head]; }
  /// The newest command, sent at the last step.
  const Command<Scalar>& lastSent(const Memory& m) const noexcept {
    return m.pipeline[m.head == 0 ? delay_ : m.head - 1];
  }
  /// The command that takes effect j periods after the one in effect now (1 ≤ j ≤ delay).
  const Command<Scalar>& comingIn(const Memory& m, int j) const noexcept {
    return m.pipeline[(m.head + j) % (delay_ + 1)];
  }
  /// Sends c: the oldest leaves, c takes its slot, head moves on to the next oldest.
  void push(Memory& m, const Command<Scalar>& c) const noexcept {
    m.pipeline[m.head] = c;
    m.head = m.head == delay_ ? 0 : m.head + 1;  // no integer division per step
  }

 private:
  int delay_;
};

}  // namespace unicycle::controller
