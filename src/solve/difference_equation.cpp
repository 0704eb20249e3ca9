// The CCDE block: fixed-size histories, shifted one place per sample.
#include "cadmus/solve/difference_equation.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "cadmus/error.hpp"

namespace cadmus::solve {
namespace {

void require_finite(const std::vector<double>& c, const char* name) {
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!std::isfinite(c[i])) {
      throw Error(ErrorCode::invalid_argument, std::string("difference equation coefficient ") +
                                                   name + "[" + std::to_string(i) +
                                                   "] is not finite");
    }
  }
}

std::vector<double> a_from(const TransferFunction& g) {
  if (!g.is_discrete()) {
    throw Error(ErrorCode::invalid_argument,
                "a difference equation needs a discrete transfer function; discretise it first");
  }
  std::vector<double> a;
  for (std::size_t i = 1; i < g.denominator().size(); ++i) a.push_back(-g.denominator()[i]);
  return a;
}

}  // namespace

DifferenceEquation::DifferenceEquation(const TransferFunction& g)
    : DifferenceEquation(a_from(g), g.numerator()) {}

DifferenceEquation::DifferenceEquation(std::vector<double> a, std::vector<double> b)
    : a_(std::move(a)), b_(std::move(b)) {
  require_finite(a_, "a");
  require_finite(b_, "b");
  if (b_.size() > a_.size() + 1) {
    throw Error(ErrorCode::improper_model,
                "difference equation has " + std::to_string(b_.size()) +
                    " input coefficients b0..bm but order " + std::to_string(a_.size()) +
                    " allows at most " + std::to_string(a_.size() + 1));
  }
  b_.resize(a_.size() + 1, 0.0);
  x_past_.assign(a_.size(), 0.0);
  u_past_.assign(a_.size(), 0.0);
}

double DifferenceEquation::weighted_history() const noexcept {
  double sum = 0.0;
  for (std::size_t i = 0; i < a_.size(); ++i) sum += a_[i] * x_past_[i] + b_[i + 1] * u_past_[i];
  return sum;
}

void DifferenceEquation::push(std::vector<double>& past, double newest) noexcept {
  if (past.empty()) return;
  std::copy_backward(past.begin(), past.end() - 1, past.end());
  past[0] = newest;
}

double DifferenceEquation::step(double u) noexcept {
  const double x = b_[0] * u + weighted_history();
  push(x_past_, x);
  push(u_past_, u);
  last_output_ = x;
  return x;
}

double DifferenceEquation::advance(double u) noexcept {
  push(u_past_, u);
  const double x = weighted_history();
  push(x_past_, x);
  last_output_ = x;
  return x;
}

void DifferenceEquation::reset() noexcept { reset(0.0, 0.0); }

void DifferenceEquation::reset(double output, double input) noexcept {
  std::fill(x_past_.begin(), x_past_.end(), output);
  std::fill(u_past_.begin(), u_past_.end(), input);
  last_output_ = output;
}

}  // namespace cadmus::solve
