// Transfer functions: normalisation, and bad input refused with a reason.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/solve/discretise.hpp"
#include "cadmus/solve/transfer_function.hpp"

namespace {

using cadmus::Error;
using cadmus::ErrorCode;
using cadmus::solve::TransferFunction;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

template <class F>
std::string error_of(F&& f, ErrorCode expected) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error thrown";
  return {};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(TransferFunction, NormalisesToMonicDenominatorAndPadsNumerator) {
  const auto g = TransferFunction::continuous({0.0, 2.0, 4.0}, {2.0, 6.0, 8.0, 10.0});
  EXPECT_EQ(g.denominator(), (std::vector<double>{1.0, 3.0, 4.0, 5.0}));
  EXPECT_EQ(g.numerator(), (std::vector<double>{0.0, 0.0, 1.0, 2.0}));
  EXPECT_EQ(g.order(), 3u);
  EXPECT_TRUE(g.strictly_proper());
  EXPECT_FALSE(g.is_discrete());
}

TEST(TransferFunction, RefusesZeroLeadingDenominator) {
  const auto msg = error_of([] { TransferFunction::continuous({1.0}, {0.0, 1.0, 2.0}); },
                            ErrorCode::invalid_argument);
  EXPECT_TRUE(contains(msg, "leading denominator coefficient is zero")) << msg;
}

TEST(TransferFunction, RefusesNonFiniteCoefficientsAndNamesThem) {
  auto msg = error_of([] { TransferFunction::continuous({1.0, nan}, {1.0, 1.0}); },
                      ErrorCode::invalid_argument);
  EXPECT_TRUE(contains(msg, "numerator coefficient 1 is not finite")) << msg;
  msg = error_of([] { TransferFunction::continuous({1.0}, {inf, 1.0}); },
                 ErrorCode::invalid_argument);
  EXPECT_TRUE(contains(msg, "denominator coefficient 0 is not finite")) << msg;
}

TEST(TransferFunction, RefusesImproperFunctions) {
  const auto msg = error_of([] { TransferFunction::continuous({1.0, 0.0, 0.0}, {1.0, 1.0}); },
                            ErrorCode::improper_model);
  EXPECT_TRUE(contains(msg, "improper: numerator order 2 exceeds denominator order 1")) << msg;
}

TEST(TransferFunction, RefusesEmptyPolynomials) {
  EXPECT_THROW(TransferFunction::continuous({}, {1.0}), Error);
  EXPECT_THROW(TransferFunction::continuous({1.0}, {}), Error);
}

TEST(TransferFunction, RefusesBadSamplingTimes) {
  for (double t : {0.0, -1e-3, nan, inf}) {
    const auto msg = error_of([t] { TransferFunction::discrete({1.0}, {1.0, -0.5}, t); },
                              ErrorCode::invalid_argument);
    EXPECT_TRUE(contains(msg, "sampling time must be positive and finite")) << msg;
    const auto g = TransferFunction::continuous({1.0}, {1.0, 1.0});
    EXPECT_THROW(cadmus::solve::zoh(g, t), Error);
    EXPECT_THROW(cadmus::solve::tustin(g, t), Error);
  }
}

TEST(TransferFunction, RefusesDiscretisingADiscreteFunction) {
  const auto gz = TransferFunction::discrete({1.0}, {1.0, -0.5}, 0.1);
  EXPECT_THROW(cadmus::solve::zoh(gz, 0.1), Error);
  EXPECT_THROW(cadmus::solve::tustin(gz, 0.1), Error);
}

}  // namespace
