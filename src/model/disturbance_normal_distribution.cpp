// Standard normal CDF and quantile (normal_distribution.hpp). The quantile is
// Wichura's AS 241 PPND16: a rational approximation in q = p - 1/2 near the
// centre, and in r = sqrt(-log(min(p, 1-p))) in the tails.
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "cadmus/model/disturbance/normal_distribution.hpp"

namespace cadmus::model {
namespace {

// Horner evaluation of c[0] + c[1] x + ... + c[7] x^7.
double polynomial(const std::array<double, 8>& c, double x) noexcept {
  double sum = c[7];
  for (int i = 6; i >= 0; --i) sum = sum * x + c[static_cast<std::size_t>(i)];
  return sum;
}

// Coefficients c[0] .. c[7] of each numerator and denominator, from AS 241.
// clang-format off
// |p - 1/2| <= 0.425: the central region, in r = 0.180625 - q^2.
constexpr std::array<double, 8> central_numerator{
    3.3871328727963666080e0, 1.3314166789178437745e2, 1.9715909503065514427e3,
    1.3731693765509461125e4, 4.5921953931549871457e4, 6.7265770927008700853e4,
    3.3430575583588128105e4, 2.5090809287301226727e3};
constexpr std::array<double, 8> central_denominator{
    1.0, 4.2313330701600911252e1, 6.8718700749205790830e2,
    5.3941960214247511077e3, 2.1213794301586595867e4, 3.9307895800092710610e4,
    2.8729085735721942674e4, 5.2264952788528545610e3};
// r <= 5 (p down to about 1e-11), in r - 1.6.
constexpr std::array<double, 8> near_tail_numerator{
    1.42343711074968357734e0, 4.63033784615654529590e0, 5.76949722146069140550e0,
    3.64784832476320460504e0, 1.27045825245236838258e0, 2.41780725177450611770e-1,
    2.27238449892691845833e-2, 7.74545014278341407640e-4};
constexpr std::array<double, 8> near_tail_denominator{
    1.0, 2.05319162663775882187e0, 1.67638483018380384940e0,
    6.89767334985100004550e-1, 1.48103976427480074590e-1, 1.51986665636164571966e-2,
    5.47593808499534494600e-4, 1.05075007164441684324e-9};
// r > 5, in r - 5.
constexpr std::array<double, 8> far_tail_numerator{
    6.65790464350110377720e0, 5.46378491116411436990e0, 1.78482653991729133580e0,
    2.96560571828504891230e-1, 2.65321895265761230930e-2, 1.24266094738807843860e-3,
    2.71155556874348757815e-5, 2.01033439929228813265e-7};
constexpr std::array<double, 8> far_tail_denominator{
    1.0, 5.99832206555887937690e-1, 1.36929880922735805310e-1,
    1.48753612908506148525e-2, 7.86869131145613259100e-4, 1.84631831751005468180e-5,
    1.42151175831644588870e-7, 2.04426310338993978564e-15};
// clang-format on

}  // namespace

double standard_normal_cdf(double x) noexcept { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

double standard_normal_pdf(double x) noexcept {
  return std::exp(-0.5 * x * x) * (0.5 * std::numbers::inv_sqrtpi * std::numbers::sqrt2);
}

double standard_normal_quantile(double p) noexcept {
  if (std::isnan(p)) return p;
  if (p <= 0.0) return -std::numeric_limits<double>::infinity();
  if (p >= 1.0) return std::numeric_limits<double>::infinity();
  const double q = p - 0.5;
  if (std::abs(q) <= 0.425) {
    const double r = 0.180625 - q * q;
    return q * polynomial(central_numerator, r) / polynomial(central_denominator, r);
  }
  // The smaller tail probability, taken from p itself (not 1 - p) in the lower
  // tail so that tiny p keep their full precision.
  const double tail = q < 0.0 ? p : 1.0 - p;
  double r = std::sqrt(-std::log(tail));
  double z = 0.0;
  if (r <= 5.0) {
    r -= 1.6;
    z = polynomial(near_tail_numerator, r) / polynomial(near_tail_denominator, r);
  } else {
    r -= 5.0;
    z = polynomial(far_tail_numerator, r) / polynomial(far_tail_denominator, r);
  }
  return q < 0.0 ? -z : z;
}

}  // namespace cadmus::model
