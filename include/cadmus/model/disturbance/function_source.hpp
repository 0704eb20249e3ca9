// A disturbance given as any function of simulated time, d = f(t) with
// t = k h (thesis section 6.3.1: "a function evaluated at run time").
#pragma once

#include <concepts>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "cadmus/model/disturbance/disturbance_source.hpp"

namespace cadmus::model {

// Fn is stored by value, so a lambda's captures live as long as the source; a
// template rather than std::function keeps the call inlinable and free of any
// allocation. The callable must not throw: it runs inside the real-time step.
template <class Fn>
requires std::regular_invocable<Fn&, double> &&
    std::convertible_to < std::invoke_result_t<Fn&, double>,
double > class FunctionSource final : public DisturbanceSource {
 public:
  // Throws cadmus::Error unless step_s is positive and finite.
  FunctionSource(Fn function_of_time_s, double step_s)
      : DisturbanceSource(step_s), function_(std::move(function_of_time_s)) {}

  [[nodiscard]] double sample(std::int64_t step) noexcept override {
    return static_cast<double>(function_(time_s(step)));
  }

 private:
  Fn function_;
};

}  // namespace cadmus::model
