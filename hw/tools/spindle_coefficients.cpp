// Writes the spindle solver's fixed-point constants (hw/rtl/spindle_solver.v) as a
// Verilog header and a C++ header, from the spindle plant file: J, b and the step
// from scenarios/spindle/spindle_ode.yaml, the ZOH difference equations from
// cadmus::solve::zoh (thesis eqs. 5.1-5.4), the motor's envelope A from its init
// line. The error bound of hw/docs/spindle_solver.md is computed here too, from
// the coefficients' actual quantisation errors.
//   spindle_coefficients PLANT.yaml OUT.vh OUT.hpp
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cadmus/solve/discretise.hpp"
#include "cadmus/solve/transfer_function.hpp"

namespace {

// An unchanged file keeps its time, so that a configure or build that makes
// the same constants does not make Verilator regenerate the models.
bool write_if_changed(const char* path, const std::string& text) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream old;
  old << in.rdbuf();
  if (in && old.str() == text) return true;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return static_cast<bool>(out);
}

__extension__ typedef unsigned __int128 u128;  // the envelope's 65-bit numerator

constexpr int kSpeedFraction = 32;   // omega in rad/s, 2^-32
constexpr int kAngleFraction = 32;   // angle and its per-step change in counts, 2^-32
constexpr int kTorqueFraction = 16;  // torque in command steps (35/512 N m), 2^-16
constexpr int kCoefficientBits = 24;
constexpr std::int64_t kCountsPerRev = 4096;     // the spindle scenario's 1024-line encoder
constexpr double kTorqueStepNm = 35.0 / 512.0;   // the torque register's step (scenario README)
constexpr double kRpm = 2.0 * std::numbers::pi / 60.0;
constexpr int kBoundSteps = 20000;               // the thesis's 20 s run (Table 5.1)

// A positive constant as C x 2^-shift with C of exactly kCoefficientBits bits.
struct Fixed {
  std::uint64_t c = 0;
  int shift = 0;
  double value = 0, error = 0;
};

Fixed quantise(double v, const char* what) {
  if (!(v > 0)) {
    std::cerr << "spindle_coefficients: " << what << " must be positive, got " << v << "\n";
    std::exit(1);
  }
  Fixed f;
  f.shift = kCoefficientBits - 1 - static_cast<int>(std::floor(std::log2(v)));
  f.c = static_cast<std::uint64_t>(std::llround(std::ldexp(v, f.shift)));
  if (f.c >> kCoefficientBits) {  // rounding carried into another bit
    --f.shift;
    f.c = static_cast<std::uint64_t>(std::llround(std::ldexp(v, f.shift)));
  }
  f.value = v;
  f.error = std::abs(std::ldexp(static_cast<double>(f.c), -f.shift) - v);
  return f;
}

double number(const YAML::Node& n, const char* what) {
  if (!n) {
    std::cerr << "spindle_coefficients: plant file has no " << what << "\n";
    std::exit(1);
  }
  return n.as<double>();
}

// "35.0, 1500 * rpm, 8000 * rpm": numbers, each optionally "* rpm".
std::vector<double> envelope_args(const std::string& init) {
  std::vector<double> out;
  std::stringstream ss(init);
  std::string part;
  while (std::getline(ss, part, ',')) {
    const bool rpm = part.find("rpm") != std::string::npos;
    out.push_back(std::stod(part) * (rpm ? kRpm : 1.0));
  }
  if (out.size() != 3) {
    std::cerr << "spindle_coefficients: models.motor.init must be T_r, w_r, w_p, got '" << init << "'\n";
    std::exit(1);
  }
  return out;
}

std::string hex(u128 v) {
  std::string s;
  do {
    s.insert(s.begin(), "0123456789abcdef"[static_cast<int>(v & 15)]);
    v >>= 4;
  } while (v);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: spindle_coefficients PLANT.yaml OUT.vh OUT.hpp\n";
    return 2;
  }
  const YAML::Node plant = YAML::LoadFile(argv[1]);
  const double J = number(plant["constants"]["J"]["value"], "constants.J.value");
  const double b = number(plant["constants"]["b"]["value"], "constants.b.value");
  const double T = number(plant["solver"]["step"], "solver.step");
  const auto env = envelope_args(plant["models"]["motor"]["init"].as<std::string>());
  using cadmus::solve::TransferFunction;
  const auto speed = cadmus::solve::zoh(TransferFunction::continuous({1.0}, {J, b}), T);
  const auto angle = cadmus::solve::zoh(TransferFunction::continuous({1.0}, {J, b, 0.0}), T);
  // speed: b1 / (z + a1); angle: (n1 z + n2) / (z^2 + d1 z + d2)
  const double a1 = speed.denominator()[1], b1 = speed.numerator()[1];
  const double d1 = angle.denominator()[1], d2 = angle.denominator()[2];
  const double n1 = angle.numerator()[1], n2 = angle.numerator()[2];
  // The solver steps the angle as theta += d, d' = (1 - alpha) d + ..., which is
  // the same equation only if its poles are 1 and the speed's pole.
  if (std::abs(1.0 + d1 + d2) > 1e-12 || std::abs(d2 + a1) > 1e-12) {
    std::cerr << "spindle_coefficients: the angle's poles are not 1 and the speed's (d1 = " << d1
              << ", d2 = " << d2 << ", a1 = " << a1 << ")\n";
    return 1;
  }
  const double counts_per_rad = kCountsPerRev / (2.0 * std::numbers::pi);
  const Fixed alpha_w = quantise(1.0 + a1, "1 - speed pole");
  const Fixed beta_w = quantise(b1 * kTorqueStepNm, "speed numerator");
  const Fixed alpha_d = quantise(1.0 - d2, "1 - angle pole");
  const Fixed n1_d = quantise(n1 * kTorqueStepNm * counts_per_rad, "angle numerator n1");
  const Fixed n2_d = quantise(n2 * kTorqueStepNm * counts_per_rad, "angle numerator n2");

  const double rated_steps = env[0] / kTorqueStepNm;  // 512 for 35 N m
  if (std::abs(rated_steps - std::round(rated_steps)) > 1e-9 || rated_steps > 1023) {
    std::cerr << "spindle_coefficients: rated torque " << env[0]
              << " N m is not a whole number of torque steps below 1024\n";
    return 1;
  }
  const auto tmax_rated = static_cast<std::uint64_t>(std::llround(rated_steps)) << kTorqueFraction;
  const auto w_rated = static_cast<std::uint64_t>(std::llround(std::ldexp(env[1], kSpeedFraction)));
  const auto w_peak = static_cast<std::uint64_t>(std::llround(std::ldexp(env[2], kSpeedFraction)));
  // Tmax = tmax_rated w_r / |w|, as floor(ENV_NUM / |w|) with w in 2^-32 rad/s.
  const u128 env_num = static_cast<u128>(tmax_rated) * w_rated;

  // The bound (hw/docs/spindle_solver.md). Per step, omega takes an error of at most
  // e_w (its two roundings, its coefficients' quantisation at the largest speed and
  // torque, the envelope's floor) and d at most e_d, both carried by the pole
  // a = 1 - alpha. Motoring (torque and speed of one sign) the envelope falls with |w|,
  // so the torque's answer to omega's error only pulls it back: |e_w| <= bw. The
  // torque difference reaches d through n1, n2 exactly as it reaches omega through
  // beta, so its part of d's error is (n1 p_k + n2 p_k-1) / beta, where p, omega's
  // error less the part due to e_w alone, is within 2 bw. The angle sums d's error.
  const double w_max = env[2], t_max = rated_steps;
  const double d_max = w_max * T * counts_per_rad;
  const double a = 1.0 - alpha_w.value;
  const double e_w = std::ldexp(1.0, -kSpeedFraction) + alpha_w.error * w_max +
                     beta_w.error * t_max + beta_w.value * std::ldexp(1.0, -kTorqueFraction);
  const double e_d = 1.5 * std::ldexp(1.0, -kAngleFraction) + alpha_d.error * d_max +
                     (n1_d.error + n2_d.error) * t_max;
  const double torque_to_d = (n1_d.value + n2_d.value) / beta_w.value;
  double bw = 0, bd = 0, bth = 0;
  for (int k = 0; k < kBoundSteps; ++k) {
    bw = a * bw + e_w;
    bd = a * bd + e_d;
    bth += bd + torque_to_d * 2.0 * bw;
  }

  std::ostringstream vh;
  vh << "// Generated by hw/tools/spindle_coefficients from " << argv[1] << ": do not edit.\n"
     << "// ZOH of 1/(J s + b) and 1/(J s^2 + b s), J = " << J << ", b = " << b << ", T = " << T
     << " s (cadmus::solve::zoh).\n";
  auto param = [&](const char* name, int bits, u128 v, const std::string& note) {
    vh << "localparam [" << bits - 1 << ":0] " << name << " = " << bits << "'h" << hex(v) << ";  // "
       << note << "\n";
  };
  auto shift = [&](const char* name, int v) { vh << "localparam integer " << name << " = " << v << ";\n"; };
  char note[160];
  std::snprintf(note, sizeof note, "1 + a1 = %.17g", alpha_w.value);
  param("ALPHA_W", kCoefficientBits, alpha_w.c, note);
  shift("ALPHA_W_SHIFT", alpha_w.shift);
  std::snprintf(note, sizeof note, "b1 x torque step = %.17g rad/s", beta_w.value);
  param("BETA_W", kCoefficientBits, beta_w.c, note);
  shift("BETA_W_SHIFT", beta_w.shift);
  std::snprintf(note, sizeof note, "1 - d2 = %.17g", alpha_d.value);
  param("ALPHA_D", kCoefficientBits, alpha_d.c, note);
  shift("ALPHA_D_SHIFT", alpha_d.shift);
  std::snprintf(note, sizeof note, "n1 in counts per torque step = %.17g", n1_d.value);
  param("N1_D", kCoefficientBits, n1_d.c, note);
  shift("N1_D_SHIFT", n1_d.shift);
  std::snprintf(note, sizeof note, "n2 in counts per torque step = %.17g", n2_d.value);
  param("N2_D", kCoefficientBits, n2_d.c, note);
  shift("N2_D_SHIFT", n2_d.shift);
  param("TMAX_RATED", 27, tmax_rated, "rated torque, torque steps x 2^16");
  param("W_RATED", 44, w_rated, "rated speed, rad/s x 2^32");
  param("W_PEAK", 44, w_peak, "peak speed, rad/s x 2^32");
  param("ENV_NUM", 72, env_num, "TMAX_RATED x W_RATED");
  shift("SPEED_FRACTION", kSpeedFraction);
  shift("ANGLE_FRACTION", kAngleFraction);
  shift("TORQUE_FRACTION", kTorqueFraction);

  std::ostringstream hpp;
  hpp << "// Generated by hw/tools/spindle_coefficients from " << argv[1] << ": do not edit.\n"
      << "#pragma once\n#include <cstdint>\nnamespace cadmus::hw::spindle {\n";
  auto c = [&](const char* name, const Fixed& f) {
    hpp << "inline constexpr std::uint64_t k" << name << " = " << f.c << "u;\n"
        << "inline constexpr int k" << name << "Shift = " << f.shift << ";\n";
  };
  c("AlphaW", alpha_w);
  c("BetaW", beta_w);
  c("AlphaD", alpha_d);
  c("N1D", n1_d);
  c("N2D", n2_d);
  hpp.precision(17);
  hpp << "inline constexpr std::int64_t kTmaxRated = " << tmax_rated << ";\n"
      << "inline constexpr std::int64_t kWRated = " << w_rated << ";\n"
      << "inline constexpr std::int64_t kWPeak = " << w_peak << ";\n"
      << "__extension__ typedef unsigned __int128 u128;\n"
      << "inline constexpr u128 kEnvNum = static_cast<u128>(kTmaxRated) * kWRated;\n"
      << "inline constexpr int kSpeedFraction = " << kSpeedFraction << ";\n"
      << "inline constexpr int kAngleFraction = " << kAngleFraction << ";\n"
      << "inline constexpr int kTorqueFraction = " << kTorqueFraction << ";\n"
      << "inline constexpr std::int64_t kCountsPerRev = " << kCountsPerRev << ";\n"
      << "inline constexpr double kTorqueStepNm = " << kTorqueStepNm << ";\n"
      << "inline constexpr double kJ = " << J << ", kB = " << b << ", kStepS = " << T << ";\n"
      << "inline constexpr double kRatedTorqueNm = " << env[0] << ", kRatedSpeed = " << env[1]
      << ", kPeakSpeed = " << env[2] << ";\n"
      << "// The stated bound over " << kBoundSteps << " steps, motoring (hw/docs/spindle_solver.md).\n"
      << "inline constexpr int kBoundSteps = " << kBoundSteps << ";\n"
      << "inline constexpr double kSpeedErrorBound = " << bw << ";  // rad/s\n"
      << "inline constexpr double kAngleErrorBoundCounts = " << bth << ";\n"
      << "}  // namespace cadmus::hw::spindle\n";
  std::cout << "spindle solver: speed bound " << bw << " rad/s, angle bound " << bth
            << " counts over " << kBoundSteps << " steps\n";
  return write_if_changed(argv[2], vh.str()) && write_if_changed(argv[3], hpp.str()) ? 0 : 1;
}
