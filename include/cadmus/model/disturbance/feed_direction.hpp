// The direction rule of thesis eq. 6.18 (thesis chapter 6): the cutting force
// opposes the feed, and acts only while the axis moves the way its reference does.
#pragma once

namespace cadmus::model {

// F_d = -F* sgn(v) when sgn(v) sgn(v*) = 1, else 0, with sgn(0) = 0: no
// force at rest, and none when the plant and the reference disagree (no
// cutting is expected then; it also keeps the force from flipping between
// +F* and -F* while v dithers about zero). v and v* in the same unit (m/s).
[[nodiscard]] constexpr double feed_opposing_force_n(double cutting_force_n, double velocity_m_s,
                                                     double reference_velocity_m_s) noexcept {
  const bool forward = velocity_m_s > 0.0 && reference_velocity_m_s > 0.0;
  const bool backward = velocity_m_s < 0.0 && reference_velocity_m_s < 0.0;
  if (forward) return -cutting_force_n;
  if (backward) return cutting_force_n;
  return 0.0;
}

}  // namespace cadmus::model
