// The spindle solver's arithmetic (hw/rtl/spindle_solver.v) in C++, bit for bit:
// the same generated constants, each product exact in 128 bits and rounded half up
// by an arithmetic shift, the same floor division for the envelope.
#pragma once

#include <cstdint>

#include "spindle_coefficients.hpp"

namespace cadmus::hw {

class SpindleFixedModel {
 public:
  // torque_cmd and torque_load in command steps x 2^16.
  void step(std::int64_t torque_cmd, std::int64_t torque_load) {
    using namespace spindle;
    const std::int64_t magnitude = torque_cmd < 0 ? -torque_cmd : torque_cmd;
    torque_motor_ = magnitude >= tmax_ ? (torque_cmd < 0 ? -tmax_ : tmax_) : torque_cmd;
    const std::int64_t net = torque_motor_ - torque_load;
    const std::int64_t w = omega_ - term(omega_, kAlphaW, kAlphaWShift) +
                           term(net, kBetaW, kTorqueFraction + kBetaWShift - kSpeedFraction);
    d_ = d_ - term(d_, kAlphaD, kAlphaDShift) +
         term(net, kN1D, kTorqueFraction + kN1DShift - kAngleFraction) +
         term(previous_net_, kN2D, kTorqueFraction + kN2DShift - kAngleFraction);
    theta_ += d_;
    omega_ = w;
    previous_net_ = net;
    const std::int64_t w_mag = w < 0 ? -w : w;
    if (w_mag <= kWRated) tmax_ = kTmaxRated;
    else if (w_mag > kWPeak) tmax_ = 0;
    else tmax_ = static_cast<std::int64_t>(kEnvNum / static_cast<spindle::u128>(w_mag));
  }

  [[nodiscard]] std::int64_t omega_raw() const { return omega_; }
  [[nodiscard]] std::int64_t theta_raw() const { return theta_; }
  [[nodiscard]] std::int64_t torque_motor_raw() const { return torque_motor_; }
  [[nodiscard]] double omega_rad_s() const { return static_cast<double>(omega_) * 0x1p-32; }
  [[nodiscard]] double theta_counts() const { return static_cast<double>(theta_) * 0x1p-32; }

 private:
  // round(a x c / 2^shift), half up, on the exact product.
  __extension__ typedef __int128 i128;
  static std::int64_t term(std::int64_t a, std::uint64_t c, int shift) {
    const i128 p = static_cast<i128>(a) * static_cast<i128>(c);
    return static_cast<std::int64_t>((p + (static_cast<i128>(1) << (shift - 1))) >> shift);
  }

  std::int64_t omega_ = 0, d_ = 0, theta_ = 0;
  std::int64_t previous_net_ = 0, torque_motor_ = 0;
  std::int64_t tmax_ = spindle::kTmaxRated;
};

}  // namespace cadmus::hw
