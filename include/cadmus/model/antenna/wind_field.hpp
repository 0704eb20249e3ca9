// Gusting wind at the antenna site (thesis listing B.4): new random
// targets for yaw, pitch and speed at random intervals, approached gradually.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/antenna/dish_wind_load.hpp"
#include "cadmus/model/disturbance/counter_random.hpp"

namespace cadmus::model::antenna {

// The wind's direction of travel: yaw from east towards north, pitch above the
// horizon (the frame of dish_wind_load.hpp). Speeds in m/s.
class WindField {
 public:
  static constexpr double speed_limit_m_s = 30.0;  // "up to 30 m/s" (thesis 4.3)
  static constexpr double yaw_rate_per_s = 0.3;    // approach rates (listing B.4)
  static constexpr double pitch_rate_per_s = 0.3;
  static constexpr double speed_rate_per_s = 0.4;
  static constexpr double pitch_swing_rad = 0.03;  // largest pitch target

  // strength = the largest speed [m/s, 0..30]; seed selects the sequence; the
  // wind starts calm (speed 0) blowing towards initial_yaw_rad. Throws
  // cadmus::Error for a strength outside [0, 30] or a non-finite yaw.
  WindField(double strength_m_s, std::uint64_t seed, double initial_yaw_rad = 0.0)
      : key_(disturbance_detail::stream_key(seed, stream_id)),
        strength_m_s_(checked_strength(strength_m_s)),
        yaw_rad_(initial_yaw_rad),
        yaw_target_rad_(initial_yaw_rad) {
    if (!std::isfinite(initial_yaw_rad)) {
      throw Error(ErrorCode::invalid_argument, "wind: initial yaw must be finite");
    }
  }

  // Advances the wind by dt [s]: draws new targets when the current interval is
  // over, then moves each value towards its target as x' = rate (target - x),
  // solved exactly over dt so the result does not depend on the step. Between
  // steps, never inside one; allocation-free.
  void step(double dt_s) noexcept {
    time_to_change_s_ -= dt_s;
    if (time_to_change_s_ <= 0.0) draw_targets();
    yaw_rad_ += (yaw_target_rad_ - yaw_rad_) * (1.0 - std::exp(-yaw_rate_per_s * dt_s));
    pitch_rad_ += (pitch_target_rad_ - pitch_rad_) * (1.0 - std::exp(-pitch_rate_per_s * dt_s));
    speed_m_s_ += (speed_target_m_s_ - speed_m_s_) * (1.0 - std::exp(-speed_rate_per_s * dt_s));
  }

  // A new strength applies from the next draw of targets (clamped to [0, 30]).
  void set_strength(double strength_m_s) noexcept {
    strength_m_s_ = std::fmin(std::fmax(strength_m_s, 0.0), speed_limit_m_s);
  }

  [[nodiscard]] double yaw_rad() const noexcept { return yaw_rad_; }
  [[nodiscard]] double pitch_rad() const noexcept { return pitch_rad_; }
  [[nodiscard]] double speed_m_s() const noexcept { return speed_m_s_; }
  [[nodiscard]] double strength_m_s() const noexcept { return strength_m_s_; }
  [[nodiscard]] double speed_target_m_s() const noexcept { return speed_target_m_s_; }
  [[nodiscard]] double yaw_target_rad() const noexcept { return yaw_target_rad_; }
  [[nodiscard]] double pitch_target_rad() const noexcept { return pitch_target_rad_; }
  [[nodiscard]] std::int64_t changes() const noexcept { return draws_ / draws_per_change; }
  [[nodiscard]] Direction direction() const noexcept {
    return Direction::from_angles(yaw_rad_, pitch_rad_);
  }

 private:
  static constexpr std::uint64_t stream_id = 0x57494e44;  // "WIND"
  static constexpr std::int64_t draws_per_change = 3;

  static double checked_strength(double s) {
    if (!(s >= 0.0 && s <= speed_limit_m_s)) {
      throw Error(ErrorCode::invalid_argument,
                  "wind: strength must be in [0, 30] m/s, got " + std::to_string(s));
    }
    return s;
  }

  [[nodiscard]] double uniform() noexcept {  // in (0, 1), the next counter-based draw
    return disturbance_detail::open_unit_interval(disturbance_detail::step_bits(key_, draws_++));
  }

  // Listing B.4's rule for direction: one coefficient c in (-1, 1) turns the yaw
  // target by (pi + 0.05 s) c^3 / 4 (mostly small turns, now and then a large
  // one; more for a stronger wind) and sets the pitch target to 0.03 c. The speed
  // target is drawn in [0, strength] and the next interval in
  // [0.5, 1.5] x (10 s + strength / 6), the listing's interval as the mean.
  void draw_targets() noexcept {
    const double c = 2.0 * uniform() - 1.0;
    const double s = strength_m_s_;
    yaw_target_rad_ += (std::numbers::pi + 0.05 * s) * c * c * c * 0.25;
    pitch_target_rad_ = pitch_swing_rad * c;
    speed_target_m_s_ = s * uniform();
    time_to_change_s_ += (10.0 + s / 6.0) * (0.5 + uniform());
  }

  std::uint64_t key_;
  std::int64_t draws_ = 0;
  double strength_m_s_;
  double time_to_change_s_ = 0.0;  // the first step draws, as at the listing's t = 0
  double yaw_rad_;
  double pitch_rad_ = 0.0;
  double speed_m_s_ = 0.0;
  double yaw_target_rad_;
  double pitch_target_rad_ = 0.0;
  double speed_target_m_s_ = 0.0;
};

}  // namespace cadmus::model::antenna
