// What a state vector is to the steppers: a contiguous, indexable range of
// floating-point numbers, fixed-size (std::array) or runtime-size (std::vector).
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <ranges>
#include <vector>

namespace cadmus::solve {

template <class S>
concept StateVector = std::ranges::contiguous_range<S> && std::ranges::sized_range<S> &&
                      std::floating_point<std::ranges::range_value_t<S>> &&
                      std::copy_constructible<S>;

// A system is any callable f(x, dxdt, t) that writes dx/dt for state x at time t,
// in the spirit of Boost.Odeint. Inputs are read from whatever the callable
// captures; the caller changes them only between steps, so they are held
// constant over a step (zero-order hold).
template <class F, class S>
concept System = StateVector<S> && std::invocable<F&, const S&, S&, double>;

namespace detail {

template <class S>
struct is_std_array : std::false_type {};
template <class T, std::size_t N>
struct is_std_array<std::array<T, N>> : std::true_type {};

// Gives scratch storage the size of `like`. For std::array this is a no-op;
// for a runtime-size state it allocates only when the size differs, which a
// stepper constructed from a prototype state never sees during stepping.
template <StateVector S>
void size_like(S& scratch, const S& like) {
  if constexpr (!is_std_array<S>::value) {
    if (scratch.size() != like.size()) scratch.resize(like.size());
  }
}

}  // namespace detail
}  // namespace cadmus::solve
