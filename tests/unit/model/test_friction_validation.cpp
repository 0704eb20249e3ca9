// Every friction model refuses impossible parameters at construction with a
// cadmus::Error that names the model, the parameter and the value it got.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/friction/friction.hpp"

namespace {

using namespace cadmus::model;

// make() must throw invalid_argument whose message contains every one of `words`.
void expect_refusal(const std::function<void()>& make, std::initializer_list<std::string> words) {
  try {
    make();
    ADD_FAILURE() << "accepted, expected a refusal mentioning " << *words.begin();
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
    const std::string message = e.what();
    for (const auto& word : words) EXPECT_NE(message.find(word), std::string::npos) << message;
  }
}

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

TEST(FrictionValidation, CoulombViscousStiction) {
  expect_refusal([] { (void)CoulombFriction(-200.0); },
                 {"Coulomb friction", "friction force", "-200"});
  expect_refusal([] { (void)CoulombFriction(nan); }, {"friction force", "nan"});
  expect_refusal([] { (void)CoulombFriction::from_coefficient(-0.1, 1000.0); },
                 {"coefficient", "-0.1"});
  expect_refusal([] { (void)CoulombFriction::from_coefficient(0.1, -5.0); },
                 {"normal force", "-5"});
  expect_refusal([] { (void)ViscousFriction(-0.0005); },
                 {"viscous friction", "coefficient b", "-0.0005"});
  expect_refusal([] { (void)ViscousFriction(0.0005, 0.0); }, {"exponent delta", "got 0"});
  expect_refusal([] { (void)ViscousFriction(0.0005, -0.5); }, {"exponent delta", "-0.5"});
  expect_refusal([] { (void)Stiction(-1.0); }, {"stiction", "stiction force", "-1"});
  EXPECT_NO_THROW(CoulombFriction(0.0));  // frictionless is a legitimate limit
  EXPECT_NO_THROW(ViscousFriction(0.0005, 2.0 / 3.0));
}

TEST(FrictionValidation, Combined) {
  const CombinedFrictionParameters good{.coulomb_force_n = 200.0,
                                        .stiction_force_n = 250.0,
                                        .viscous_coefficient = 0.0,
                                        .viscous_exponent = 1.0,
                                        .zero_band_m_s = 1e-4};
  EXPECT_NO_THROW(CombinedFriction{good});
  auto with = [&](auto change) {
    CombinedFrictionParameters p = good;
    change(p);
    return [p] { (void)CombinedFriction{p}; };
  };
  expect_refusal(with([](auto& p) { p.coulomb_force_n = -1.0; }),
                 {"combined friction", "Coulomb force", "-1"});
  expect_refusal(with([](auto& p) { p.stiction_force_n = 150.0; }),
                 {"combined friction", "stiction force", "150", "200"});
  expect_refusal(with([](auto& p) { p.viscous_coefficient = -2.0; }),
                 {"viscous coefficient", "-2"});
  expect_refusal(with([](auto& p) { p.viscous_exponent = 0.0; }), {"viscous exponent", "0"});
  expect_refusal(with([](auto& p) { p.zero_band_m_s = -1e-6; }),
                 {"combined friction", "band eps", "-1e-06"});
}

TEST(FrictionValidation, Dahl) {
  expect_refusal([] { (void)DahlFriction(-2e6, 200.0); },
                 {"Dahl friction", "stiffness sigma", "-2e+06"});
  expect_refusal([] { (void)DahlFriction(2e6, 0.0); }, {"Coulomb force F_c", "got 0"});
  expect_refusal([] { (void)DahlFriction(2e6, 200.0, -1.0); }, {"exponent alpha", "-1"});
  expect_refusal([] { (void)DahlFriction(2e6, 200.0, inf); }, {"exponent alpha", "inf"});
}

TEST(FrictionValidation, Bristle) {
  expect_refusal([] { (void)BristleFriction(0, 6e5, 1e-5, 1); },
                 {"bristle friction", "count N", "0"});
  expect_refusal([] { (void)BristleFriction(-3, 6e5, 1e-5, 1); }, {"count N", "-3"});
  expect_refusal([] { (void)BristleFriction(100, -6e5, 1e-5, 1); },
                 {"stiffness sigma0", "-600000"});
  expect_refusal([] { (void)BristleFriction(100, 6e5, 0.0, 1); },
                 {"break deflection delta_s", "got 0"});
  expect_refusal([] { (void)BristleFriction(100, 6e5, -1e-5, 1); }, {"delta_s", "-1e-05"});
  expect_refusal([] { (void)BristleFriction(100, 6e5, 1e-5, 1, nan); },
                 {"initial position", "nan"});
}

TEST(FrictionValidation, ResetIntegrator) {
  expect_refusal([] { (void)ResetIntegratorFriction(-2e7, 1e5, 0.25, 1e-5); },
                 {"reset integrator", "stiffness sigma0", "-2e+07"});
  expect_refusal([] { (void)ResetIntegratorFriction(2e7, -1.0, 0.25, 1e-5); },
                 {"damping sigma1", "-1"});
  expect_refusal([] { (void)ResetIntegratorFriction(2e7, 1e5, -0.25, 1e-5); },
                 {"stiction gain a", "-0.25"});
  expect_refusal([] { (void)ResetIntegratorFriction(2e7, 1e5, 0.25, 0.0); },
                 {"rupture deflection z0", "0"});
  expect_refusal(
      [] { (void)ResetIntegratorFriction([](double) { return 2e7; }, 1e5, 0.25, -1e-5); },
      {"z0", "-1e-05"});
}

TEST(FrictionValidation, LuGre) {
  const LuGreParameters good{.stiffness_n_per_m = 1e7,
                             .damping_n_s_per_m = 3e4,
                             .viscous_n_s_per_m = 40.0,
                             .coulomb_force_n = 200.0,
                             .stiction_force_n = 250.0,
                             .stribeck_velocity_m_s = 0.01,
                             .damping_velocity_m_s = 0.1};
  EXPECT_NO_THROW(LuGreFriction{good});
  auto with = [&](auto change) {
    LuGreParameters p = good;
    change(p);
    return [p] { (void)LuGreFriction{p}; };
  };
  expect_refusal(with([](auto& p) { p.stiffness_n_per_m = 0.0; }), {"LuGre", "sigma0", "0"});
  expect_refusal(with([](auto& p) { p.damping_n_s_per_m = -3.0; }), {"damping sigma1", "-3"});
  expect_refusal(with([](auto& p) { p.viscous_n_s_per_m = -40.0; }), {"alpha2", "-40"});
  expect_refusal(with([](auto& p) { p.coulomb_force_n = 0.0; }), {"Coulomb force alpha0", "0"});
  expect_refusal(with([](auto& p) { p.stiction_force_n = 199.0; }), {"stiction force", "199"});
  expect_refusal(with([](auto& p) { p.stribeck_velocity_m_s = -0.01; }),
                 {"Stribeck velocity v0", "-0.01"});
  expect_refusal(with([](auto& p) { p.damping_velocity_m_s = 0.0; }), {"damping velocity vd", "0"});
  expect_refusal(with([](auto& p) { p.damping_velocity_m_s = nan; }), {"vd", "nan"});
  // An infinite vd is the documented way to keep sigma1 constant.
  EXPECT_NO_THROW(with([](auto& p) { p.damping_velocity_m_s = inf; })());
}

}  // namespace
