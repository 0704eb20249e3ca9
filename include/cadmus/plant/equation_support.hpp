// Names a plant's equations can use without declaring them: pi, rpm (rad/s per
// rpm), and sgn with sgn(0) = 0, the sign function of the friction laws.
#pragma once

#include <numbers>

namespace cadmus::plant::support {

inline constexpr double pi = std::numbers::pi;
inline constexpr double rpm = std::numbers::pi / 30.0;  // 1 rpm in rad/s

template <class T>
[[nodiscard]] constexpr T sgn(T v) noexcept {
  return static_cast<T>((T(0) < v) - (v < T(0)));
}

}  // namespace cadmus::plant::support
