// The satellite pass the antenna tracks (thesis listing B.5): it rises at
// t = 0, culminates and sets, and matches an independent numpy computation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/antenna/satellite_tracker.hpp"

namespace fs = std::filesystem;
using cadmus::model::antenna::OrbitParameters;
using cadmus::model::antenna::SatelliteTracker;

namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double eps = 0x1p-52;
// Elevation is an atan2 of coordinates of size up to the orbit radius R over a
// slant range of at least the altitude: rounding of order 16 eps R / altitude.
const double elevation_rounding = 16 * eps * 6571e3 / 200e3;

TEST(SatellitePass, RisesThroughMinusOneDegreeAtTimeZero) {
  const SatelliteTracker sat;
  EXPECT_NEAR(sat.look_angles(0.0).elevation_rad, -1.0 * deg, elevation_rounding);
  // Rising: one second later the satellite is higher, one second earlier lower.
  EXPECT_GT(sat.look_angles(1.0).elevation_rad, -1.0 * deg);
  EXPECT_LT(sat.look_angles(-1.0).elevation_rad, -1.0 * deg);
  EXPECT_GE(sat.rise_phase_rad(), 0.0);
  EXPECT_LT(sat.rise_phase_rad(), 2 * std::numbers::pi);
}

TEST(SatellitePass, CulminatesAndSetsAboutTwoAndAHalfMinutesLater) {
  const SatelliteTracker sat;
  const double t_set = sat.set_time_s();
  // The chord of a near-overhead pass: 2 x 15.2 degrees of orbit (the -1 degree
  // horizon at 200 km) at 0.2 degree/s less the Earth's turn: about 155 s.
  EXPECT_GT(t_set, 2.4 * 60.0);
  EXPECT_LT(t_set, 2.7 * 60.0);
  EXPECT_NEAR(sat.look_angles(t_set).elevation_rad, -1.0 * deg, elevation_rounding);
  EXPECT_GT(sat.look_angles(t_set - 1.0).elevation_rad, -1.0 * deg);
  EXPECT_LT(sat.look_angles(t_set + 1.0).elevation_rad, -1.0 * deg);
  // Above the rise level all the way between (sampled every second).
  for (int k = 1; k < static_cast<int>(t_set); ++k) {
    ASSERT_GT(sat.look_angles(k).elevation_rad, -1.0 * deg) << "at " << k << " s";
  }
  // One maximum, in the middle of the pass to within the Earth's small turn.
  const double top = sat.culmination_time_s();
  EXPECT_NEAR(top, t_set / 2, 1.0);
  // Nearly overhead: the descending node passes 0.01 rad east of the antenna.
  EXPECT_GT(sat.max_elevation_rad(), 80.0 * deg);
  EXPECT_LT(sat.max_elevation_rad(), 90.0 * deg);
  EXPECT_GE(sat.max_elevation_rad(), sat.look_angles(top - 0.5).elevation_rad);
  EXPECT_GE(sat.max_elevation_rad(), sat.look_angles(top + 0.5).elevation_rad);
}

TEST(SatellitePass, AnglesFollowTheDocumentedConventions) {
  const SatelliteTracker sat;
  for (double t = 0.0; t <= sat.set_time_s(); t += 5.0) {
    const auto a = sat.look_angles(t);
    EXPECT_GT(a.azimuth_rad, -std::numbers::pi);
    EXPECT_LE(a.azimuth_rad, std::numbers::pi);
    EXPECT_LE(std::abs(a.elevation_rad), std::numbers::pi / 2);
  }
}

TEST(SatellitePass, RefusesAnOrbitThatNeverRises) {
  OrbitParameters p;
  p.node_longitude_rad = std::numbers::pi / 2;  // southern apex 15 degrees south: below the horizon
  p.rise_elevation_rad = 0.0;
  EXPECT_THROW(SatelliteTracker{p}, cadmus::Error);
  OrbitParameters bad;
  bad.period_s = -1.0;
  EXPECT_THROW(SatelliteTracker{bad}, cadmus::Error);
}

// The fixture antenna_satellite_numpy (tests/integration/antenna.cmake) writes the
// independent geometry; ctest runs it before this test.
TEST(SatelliteAgainstNumpy, AnglesRisePhaseAndSetTimeAgree) {
  const fs::path file = fs::path(CADMUS_BINARY_DIR) / "tests/antenna/satellite_numpy.txt";
  std::ifstream in(file);
  ASSERT_TRUE(in) << "missing " << file << ": run `ctest -R SatelliteAgainstNumpy`";
  std::string line;
  std::getline(in, line);  // header
  std::getline(in, line);
  double u0 = 0, u_tol = 0, t_set = 0, t_tol = 0, top = 0;
  std::istringstream(line) >> u0 >> u_tol >> t_set >> t_tol >> top;
  const SatelliteTracker sat;
  EXPECT_NEAR(sat.rise_phase_rad(), u0, u_tol);
  EXPECT_NEAR(sat.set_time_s(), t_set, t_tol);
  std::getline(in, line);  // header
  int rows = 0;
  for (double t, az, az_tol, el, el_tol; in >> t >> az >> az_tol >> el >> el_tol; ++rows) {
    const auto a = sat.look_angles(t);
    EXPECT_NEAR(a.azimuth_rad, az, az_tol) << "at " << t << " s";
    EXPECT_NEAR(a.elevation_rad, el, el_tol) << "at " << t << " s";
  }
  EXPECT_EQ(rows, 43);
}

}  // namespace
