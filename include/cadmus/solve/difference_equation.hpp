// A constant-coefficient difference equation (CCDE, thesis eq. 3.68, with the
// direct-feedthrough term b0 that Tustin models need):
//   x(k) = a1 x(k-1) + ... + an x(k-n) + b0 u(k) + b1 u(k-1) + ... + bn u(k-n)
// It keeps its own history, steps one sample at a time and allocates only
// when constructed. From G(z) = N(z)/D(z) with D monic: a_i = -D_i, b_j = N_j
// (the thesis's a_i = alpha'_(n-i)/alpha'_n drops this minus sign).
#pragma once

#include <cstddef>
#include <vector>

#include "cadmus/solve/transfer_function.hpp"

namespace cadmus::solve {

class DifferenceEquation {
 public:
  // From a discrete transfer function. Throws cadmus::Error if g is continuous.
  explicit DifferenceEquation(const TransferFunction& g);

  // From coefficients a = (a1..an) and b = (b0..bn); b may be shorter than
  // n + 1 (missing trailing terms are zero) but not longer. Throws
  // cadmus::Error on non-finite coefficients or when b is longer than n + 1.
  DifferenceEquation(std::vector<double> a, std::vector<double> b);

  // Takes u(k) and returns x(k): the usual filter form, valid with feedthrough.
  double step(double u) noexcept;

  // Takes u(k), held over the coming sample, and returns x(k + 1): the form a
  // sampled plant uses, whose output at the next instant answers this input.
  // Only for strictly proper equations (b0 == 0; see strictly_proper()).
  double advance(double u) noexcept;

  // All past outputs and inputs zero: the system at rest.
  void reset() noexcept;
  // All past outputs equal to `output` and past inputs to `input` (an
  // equilibrium when output == G(1) input).
  void reset(double output, double input) noexcept;

  // The most recent output.
  [[nodiscard]] double output() const noexcept { return last_output_; }
  [[nodiscard]] std::size_t order() const noexcept { return a_.size(); }
  [[nodiscard]] bool strictly_proper() const noexcept { return b_[0] == 0.0; }
  [[nodiscard]] const std::vector<double>& a() const noexcept { return a_; }
  [[nodiscard]] const std::vector<double>& b() const noexcept { return b_; }

 private:
  [[nodiscard]] double weighted_history() const noexcept;
  static void push(std::vector<double>& past, double newest) noexcept;

  std::vector<double> a_;       // a1..an
  std::vector<double> b_;       // b0..bn
  std::vector<double> x_past_;  // x(k-1)..x(k-n), newest first
  std::vector<double> u_past_;  // u(k-1)..u(k-n), newest first
  double last_output_ = 0.0;
};

}  // namespace cadmus::solve
