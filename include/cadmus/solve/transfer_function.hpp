// A single-input single-output transfer function, continuous G(s) or discrete
// G(z), as numerator and denominator coefficients, highest power first (the
// order MATLAB and scipy use). Thesis eqs. 3.60 (continuous) and 3.65 (discrete).
#pragma once

#include <cstddef>
#include <vector>

namespace cadmus::solve {

class TransferFunction {
 public:
  // G(s) = num(s) / den(s). Throws cadmus::Error when a coefficient is not
  // finite, the leading denominator coefficient is zero, or the function is
  // improper (numerator of higher order than denominator).
  static TransferFunction continuous(std::vector<double> num, std::vector<double> den);

  // G(z) = num(z) / den(z) for sampling time sample_time_s > 0; same checks.
  static TransferFunction discrete(std::vector<double> num, std::vector<double> den,
                                   double sample_time_s);

  // Normalised so that denominator()[0] == 1; the numerator is padded with
  // leading zeros to the denominator's length, so index i of both is the
  // coefficient of the same power, s^(order - i) or z^(order - i).
  [[nodiscard]] const std::vector<double>& numerator() const noexcept { return num_; }
  [[nodiscard]] const std::vector<double>& denominator() const noexcept { return den_; }
  [[nodiscard]] std::size_t order() const noexcept { return den_.size() - 1; }
  [[nodiscard]] bool is_discrete() const noexcept { return sample_time_s_ > 0.0; }
  // Zero for a continuous function.
  [[nodiscard]] double sample_time_s() const noexcept { return sample_time_s_; }
  // True when the numerator's leading coefficient is zero (no direct feedthrough).
  [[nodiscard]] bool strictly_proper() const noexcept { return num_.front() == 0.0; }

 private:
  TransferFunction(std::vector<double> num, std::vector<double> den, double sample_time_s);

  std::vector<double> num_;
  std::vector<double> den_;
  double sample_time_s_;
};

}  // namespace cadmus::solve
