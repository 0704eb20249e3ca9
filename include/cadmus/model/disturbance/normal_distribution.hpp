// The standard normal distribution's CDF and quantile, used to draw normal and
// truncated-normal disturbances by inversion (thesis section 6.3.1).
#pragma once

namespace cadmus::model {

// Phi(x) = erfc(-x / sqrt 2) / 2; accurate to a few ulp in the lower tail,
// where a truncated window is mapped before it is sampled.
[[nodiscard]] double standard_normal_cdf(double x) noexcept;

// Phi^-1(p) by Wichura's algorithm AS 241 (PPND16, Applied Statistics 37,
// 1988), relative error about 1e-16 for p in (0, 1); -inf at p <= 0, +inf at
// p >= 1, NaN for NaN.
[[nodiscard]] double standard_normal_quantile(double p) noexcept;

// The density phi(x) = exp(-x^2 / 2) / sqrt(2 pi).
[[nodiscard]] double standard_normal_pdf(double x) noexcept;

}  // namespace cadmus::model
