// Validation and normalisation of transfer functions.
#include "cadmus/solve/transfer_function.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "cadmus/error.hpp"

namespace cadmus::solve {
namespace {

void require_finite(const std::vector<double>& coefficients, const char* which) {
  for (std::size_t i = 0; i < coefficients.size(); ++i) {
    if (!std::isfinite(coefficients[i])) {
      throw Error(ErrorCode::invalid_argument,
                  std::string("transfer function ") + which + " coefficient " +
                      std::to_string(i) + " is not finite (" + std::to_string(coefficients[i]) +
                      ")");
    }
  }
}

// Leading zeros of the numerator carry no meaning (0 s^2 + s + 1 is s + 1).
std::vector<double> strip_leading_zeros(std::vector<double> p) {
  std::size_t first = 0;
  while (first + 1 < p.size() && p[first] == 0.0) ++first;
  p.erase(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(first));
  return p;
}

}  // namespace

TransferFunction TransferFunction::continuous(std::vector<double> num, std::vector<double> den) {
  return TransferFunction(std::move(num), std::move(den), 0.0);
}

TransferFunction TransferFunction::discrete(std::vector<double> num, std::vector<double> den,
                                            double sample_time_s) {
  if (!(sample_time_s > 0.0) || !std::isfinite(sample_time_s)) {
    throw Error(ErrorCode::invalid_argument,
                "sampling time must be positive and finite, got " + std::to_string(sample_time_s));
  }
  return TransferFunction(std::move(num), std::move(den), sample_time_s);
}

TransferFunction::TransferFunction(std::vector<double> num, std::vector<double> den,
                                   double sample_time_s)
    : sample_time_s_(sample_time_s) {
  if (num.empty()) throw Error(ErrorCode::invalid_argument, "transfer function numerator is empty");
  if (den.empty()) {
    throw Error(ErrorCode::invalid_argument, "transfer function denominator is empty");
  }
  require_finite(num, "numerator");
  require_finite(den, "denominator");
  if (den.front() == 0.0) {
    throw Error(ErrorCode::invalid_argument,
                "transfer function leading denominator coefficient is zero");
  }
  num = strip_leading_zeros(std::move(num));
  if (num.size() > den.size()) {
    throw Error(ErrorCode::improper_model,
                "transfer function is improper: numerator order " +
                    std::to_string(num.size() - 1) + " exceeds denominator order " +
                    std::to_string(den.size() - 1));
  }
  const double lead = den.front();
  num_.assign(den.size() - num.size(), 0.0);
  for (double c : num) num_.push_back(c / lead);
  for (double c : den) den_.push_back(c / lead);
}

}  // namespace cadmus::solve
