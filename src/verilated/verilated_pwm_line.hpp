// rtl/pwm_receiver.v as a PwmChannel: the C++ PwmGenerator stands for the sender's
// PWM output, and the receiver core counts its level tick by tick, in place of
// emulate::PwmLine's C++ receiver. The duty comes from rtl/duty_divider.v, the
// receiver's own divider module, as a second model fed with the receiver's latch: on
// the chip it takes 33 ticks after the window ends, inside the next period, whose
// level is not known until the next value is sent; the divider depends only on the
// latched high time, so its answer is the one the receiver gives 33 ticks later.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <verilated.h>

#include "cadmus/emulate/pwm_channel.hpp"
#include "cadmus/emulate/pwm_duty.hpp"
#include "cadmus/emulate/pwm_generator.hpp"
#include "cadmus/error.hpp"
#include "clock.hpp"

namespace cadmus::verilated {

template <class Receiver, class Divider>
class VerilatedPwmLine final : public emulate::PwmChannel {
 public:
  // Throws cadmus::Error(invalid_argument) as PwmLine does for a period that is not
  // positive or a phase outside 0 .. period - 1; the models' period is fixed (PERIOD_TICKS).
  VerilatedPwmLine(std::int64_t period_ticks, std::int64_t receiver_phase_ticks)
      : generator_(period_ticks), phase_(receiver_phase_ticks) {
    if (phase_ < 0 || phase_ >= period_ticks)
      throw Error(ErrorCode::invalid_argument,
                  "PWM line: receiver phase must be in 0.." + std::to_string(period_ticks - 1) +
                      " ticks, got " + std::to_string(phase_));
    receiver_->pwm_in = 0;
    divider_->start = 0;
    reset(*receiver_);
    reset(*divider_);
  }
  ~VerilatedPwmLine() override {
    receiver_->final();
    divider_->final();
  }
  VerilatedPwmLine(const VerilatedPwmLine&) = delete;
  VerilatedPwmLine& operator=(const VerilatedPwmLine&) = delete;

  [[nodiscard]] std::uint16_t transmit(std::uint16_t value) noexcept override {
    const std::int64_t period = generator_.period_ticks();
    const std::int64_t start = generator_.next_period_start_tick();
    const auto edges = generator_.next_period(emulate::high_ticks_for_10bit(value, period));
    const emulate::PwmEdge* edge = edges.begin();
    for (std::int64_t t = start; t < start + period; ++t) {
      for (; edge != edges.end() && edge->tick <= t; ++edge) level_ = edge->level;
      // The receiver leaves reset `phase` ticks after the sender starts: its windows
      // are [phase + j P, phase + (j+1) P), as PwmLine's receiver's.
      if (t < phase_) continue;
      receiver_->pwm_in = level_ ? 1 : 0;
      posedge(*receiver_);
      if (receiver_->latched != 0) duty_ = divide(receiver_->high_ticks);
    }
    return duty_;
  }

 private:
  // The divider as the receiver drives it: `start` one tick with the latched high time.
  std::uint16_t divide(std::uint32_t high_ticks) noexcept {
    divider_->high_ticks = high_ticks;
    divider_->start = 1;
    posedge(*divider_);
    divider_->start = 0;
    for (int t = 0; divider_->done == 0 && t < 64; ++t) posedge(*divider_);
    return static_cast<std::uint16_t>(divider_->duty);
  }

  emulate::PwmGenerator generator_;
  std::int64_t phase_;
  bool level_ = false;
  std::uint16_t duty_ = 0;  // 0 before the first window ends, as PwmLine's receiver
  std::unique_ptr<VerilatedContext> context_ = std::make_unique<VerilatedContext>();
  std::unique_ptr<Receiver> receiver_ = std::make_unique<Receiver>(context_.get(), "receiver");
  std::unique_ptr<Divider> divider_ = std::make_unique<Divider>(context_.get(), "divider");
};

}  // namespace cadmus::verilated
