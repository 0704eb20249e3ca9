// The G-code reader, the path geometry, the trapezoidal feed profile and the
// `source: gcode` sampling (include/cadmus/model/trajectory/), against
// closed-form circles and trapezoids.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/trajectory/gcode_source.hpp"

namespace {

using namespace cadmus::model::trajectory;
constexpr double pi = std::numbers::pi;

// The message of the cadmus::Error that f throws ("" when it throws none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const cadmus::Error& e) {
    return e.what();
  }
  return "";
}

TEST(GcodeParser, EachWord) {
  const auto p = parse_gcode(
      "N10 G21 G90 G17 (modes) ; comment\n"
      "G0 X10 Y-5 Z2\n"
      "G1 Z-1 F300\n"
      "X20\n"                      // G1 is modal
      "G3 X30 Y5 I0 J10 F1200\n"   // counter-clockwise, centre (20, 5)
      "G2 X20 Y15 I-10\n"          // clockwise, J omitted = 0: centre (20, 5)
      "g01 x 5.\n",                // lower case, a space between letter and number
      "t.ngc");
  ASSERT_EQ(p.moves.size(), 6u);
  EXPECT_EQ(p.file, "t.ngc");
  const Move& rapid = p.moves[0];
  EXPECT_EQ(rapid.kind, MoveKind::rapid);
  EXPECT_EQ(rapid.line, 2u);
  EXPECT_DOUBLE_EQ(rapid.end.x_m, 0.010);
  EXPECT_DOUBLE_EQ(rapid.end.y_m, -0.005);
  EXPECT_DOUBLE_EQ(rapid.end.z_m, 0.002);
  EXPECT_EQ(rapid.feed_m_s, 0.0);
  EXPECT_EQ(p.moves[1].kind, MoveKind::linear);
  EXPECT_DOUBLE_EQ(p.moves[1].feed_m_s, 300e-3 / 60.0);  // F in mm/min
  EXPECT_DOUBLE_EQ(p.moves[1].start.z_m, 0.002);
  EXPECT_DOUBLE_EQ(p.moves[1].end.z_m, -0.001);
  EXPECT_EQ(p.moves[2].kind, MoveKind::linear);
  EXPECT_DOUBLE_EQ(p.moves[2].end.x_m, 0.020);
  EXPECT_DOUBLE_EQ(p.moves[2].feed_m_s, 300e-3 / 60.0);  // F is modal
  EXPECT_EQ(p.moves[3].kind, MoveKind::arc_counterclockwise);
  EXPECT_DOUBLE_EQ(p.moves[3].centre_x_m, 0.020);
  EXPECT_DOUBLE_EQ(p.moves[3].centre_y_m, 0.005);
  EXPECT_DOUBLE_EQ(p.moves[3].feed_m_s, 1200e-3 / 60.0);
  EXPECT_EQ(p.moves[4].kind, MoveKind::arc_clockwise);
  EXPECT_DOUBLE_EQ(p.moves[4].centre_x_m, 0.020);
  EXPECT_DOUBLE_EQ(p.moves[4].centre_y_m, 0.005);
  EXPECT_DOUBLE_EQ(p.moves[5].end.x_m, 0.005);
  EXPECT_EQ(p.moves[5].line, 7u);
}

TEST(GcodeParser, DropsMovesOfNoLength) {
  const auto p = parse_gcode("G1 X0 Y0 F100\nG1 X1\nG1 X1\n", "t.ngc");
  ASSERT_EQ(p.moves.size(), 1u);
  EXPECT_EQ(p.moves[0].line, 2u);
}

TEST(GcodeParser, ErrorsNameFileLineAndColumn) {
  auto parse = [](const char* text) { return error_of([&] { (void)parse_gcode(text, "p.ngc"); }); };
  EXPECT_EQ(parse("G1 X1 F100\nG1 X2 M3\n"),
            "p.ngc:2:7: unknown G-code word 'M3'; this reader knows G0 G1 G2 G3 G17 G21 G90, X Y Z I J F, N");
  EXPECT_EQ(parse("G20\n").substr(0, 37), "p.ngc:1:1: unknown G-code word 'G20';");
  EXPECT_EQ(parse("G1 X1\n"), "p.ngc:1:1: a feed move (G1, G2, G3) before any feed F was set");
  EXPECT_EQ(parse("X1\n"), "p.ngc:1:1: an axis word with no motion mode set (G0, G1, G2 or G3)");
  EXPECT_EQ(parse("G1 X1 X2 F9\n"), "p.ngc:1:7: word 'X' given twice in one block");
  EXPECT_EQ(parse("G1 X F9\n"), "p.ngc:1:4: word 'X' needs a number, got ''");
  EXPECT_EQ(parse("G1 X1..2 F9\n"), "p.ngc:1:4: word 'X' needs a number, got '1..2'");
  EXPECT_EQ(parse("G1 X1 F0\n"), "p.ngc:1:7: feed F must be positive (mm/min)");
  EXPECT_EQ(parse("G1 X1 (open\n"), "p.ngc:1:7: comment '(' is not closed on its line");
  EXPECT_EQ(parse("G1 X1 I2 F9\n"), "p.ngc:1:7: I and J belong to arcs (G2, G3) only");
  EXPECT_EQ(parse("G2 X1 F9\n"), "p.ngc:1:4: an arc (G2, G3) needs its centre: I and/or J");
  EXPECT_EQ(parse("G2 X10 Y0 I4 F9\n"),
            "p.ngc:1:4: the arc's end is not on its circle: radius 4 mm at the start, 6 mm at the end");
  EXPECT_EQ(parse("G2 X10 Z1 I5 F9\n"),
            "p.ngc:1:8: an arc must stay in the XY plane: Z changes (helices are not in this subset)");
  EXPECT_EQ(parse("G0 G1 X1\n"), "p.ngc:1:4: two motion modes (G0-G3) in one block");
}

TEST(GcodeParser, MissingFileIsNamed) {
  EXPECT_EQ(error_of([] { (void)read_gcode_file("/nonexistent/part.ngc"); }),
            "G-code file '/nonexistent/part.ngc': cannot be read (no such file, or no permission)");
}

// Every point of an arc on the analytic circle, the angle moving the right way.
void expect_on_circle(const Move& m, double sweep_rad) {
  const PathSegment arc(m);
  const double r = std::hypot(m.start.x_m - m.centre_x_m, m.start.y_m - m.centre_y_m);
  EXPECT_NEAR(arc.length_m(), r * std::abs(sweep_rad), 1e-15);
  const double a0 = std::atan2(m.start.y_m - m.centre_y_m, m.start.x_m - m.centre_x_m);
  for (int i = 0; i <= 16; ++i) {
    const double s = arc.length_m() * i / 16.0;
    const double a = a0 + sweep_rad * i / 16.0;
    const Point p = arc.point_at(s);
    EXPECT_NEAR(p.x_m, m.centre_x_m + r * std::cos(a), 1e-15) << i;
    EXPECT_NEAR(p.y_m, m.centre_y_m + r * std::sin(a), 1e-15) << i;
    EXPECT_EQ(p.z_m, m.start.z_m);
    // The direction of travel: the circle's tangent, d/ds of the point.
    const Point d = arc.direction_at(s);
    const double turn = sweep_rad > 0 ? 1.0 : -1.0;
    EXPECT_NEAR(d.x_m, -turn * std::sin(a), 1e-12) << i;
    EXPECT_NEAR(d.y_m, turn * std::cos(a), 1e-12) << i;
  }
}

TEST(PathSegment, ArcsBothDirectionsOnTheAnalyticCircle) {
  // From (10, 0) mm about (0, 0): to (0, 10) counter-clockwise is a quarter,
  // clockwise three quarters; the same point again is a full circle.
  const auto p = parse_gcode(
      "G0 X10 Y0 Z-1\n"
      "G3 X0 Y10 I-10 J0 F600\n"
      "G0 X10 Y0\n"
      "G2 X0 Y10 I-10 J0\n"
      "G0 X10 Y0\n"
      "G3 X10 Y0 I-10\n"
      "G2 X10 Y0 I-10\n",
      "arcs.ngc");
  ASSERT_EQ(p.moves.size(), 7u);
  expect_on_circle(p.moves[1], pi / 2);
  expect_on_circle(p.moves[3], -3 * pi / 2);
  expect_on_circle(p.moves[5], 2 * pi);
  expect_on_circle(p.moves[6], -2 * pi);
}

TEST(PathSegment, ExtentIncludesTheArcsQuadrantPoints) {
  const auto p = parse_gcode("G0 X10\nG2 X0 Y10 I-10 F600\n", "e.ngc");  // three quarters clockwise
  const PathSegment arc(p.moves[1]);
  const auto [x_lo, x_hi] = arc.extent_m(Axis::x);
  const auto [y_lo, y_hi] = arc.extent_m(Axis::y);
  EXPECT_NEAR(x_lo, -0.010, 1e-15);  // passes 180 degrees
  EXPECT_NEAR(x_hi, 0.010, 1e-15);
  EXPECT_NEAR(y_lo, -0.010, 1e-15);  // passes 270 degrees
  EXPECT_NEAR(y_hi, 0.010, 1e-15);   // the end point
  const PathSegment quarter(parse_gcode("G0 X10\nG3 X0 Y10 I-10 F600\n", "e.ngc").moves[1]);
  EXPECT_NEAR(quarter.extent_m(Axis::x).first, 0.0, 1e-15);  // passes no quadrant point
  EXPECT_NEAR(quarter.extent_m(Axis::y).second, 0.010, 1e-15);
}

TEST(TrapezoidProfile, MatchesTheAnalyticTrapezoid) {
  // L = 0.1 m, v = 0.02 m/s, a = 0.5 m/s^2: ramps of 0.04 s over 0.4 mm each,
  // cruise (0.1 - 0.0008) / 0.02 = 4.96 s, total 5.04 s.
  const TrapezoidProfile f(0.1, 0.02, 0.5);
  EXPECT_NEAR(f.duration_s(), 5.04, 1e-12);
  EXPECT_DOUBLE_EQ(f.peak_speed_m_s(), 0.02);
  for (double t = 0.0; t <= 5.04; t += 0.0013) {
    double s, v;
    if (t < 0.04) {
      s = 0.25 * t * t, v = 0.5 * t;
    } else if (t < 5.0) {
      s = 0.0004 + 0.02 * (t - 0.04), v = 0.02;
    } else {
      s = 0.1 - 0.25 * (5.04 - t) * (5.04 - t), v = 0.5 * (5.04 - t);
    }
    EXPECT_NEAR(f.distance_at(t), s, 1e-15) << t;
    EXPECT_NEAR(f.speed_at(t), v, 1e-14) << t;
  }
  EXPECT_EQ(f.distance_at(-1.0), 0.0);
  EXPECT_EQ(f.distance_at(9.0), 0.1);
  EXPECT_EQ(f.speed_at(9.0), 0.0);
}

TEST(TrapezoidProfile, ShortMoveIsATriangle) {
  // L = 0.2 mm at a = 0.5: peak sqrt(L a) = 0.01 m/s, below the 0.02 asked for.
  const TrapezoidProfile f(0.0002, 0.02, 0.5);
  EXPECT_NEAR(f.peak_speed_m_s(), 0.01, 1e-15);
  EXPECT_NEAR(f.duration_s(), 0.04, 1e-15);
  EXPECT_NEAR(f.distance_at(0.02), 0.0001, 1e-16);
  EXPECT_NEAR(f.speed_at(0.02), 0.01, 1e-15);
  EXPECT_NEAR(f.distance_at(0.03), 0.0002 - 0.25 * 0.01 * 0.01, 1e-16);
}

TEST(TrapezoidProfile, RefusesBadSettings) {
  EXPECT_THROW(TrapezoidProfile(0.1, 0.0, 0.5), cadmus::Error);
  EXPECT_THROW(TrapezoidProfile(0.1, 0.02, -1.0), cadmus::Error);
  EXPECT_THROW(TrapezoidProfile(-0.1, 0.02, 0.5), cadmus::Error);
}

TEST(Trajectory, MovesFollowEachOtherStoppingAtCorners) {
  // G0 10 mm at the rapid 0.1 m/s, then 10 mm along y at 0.01 m/s, a = 0.5.
  const Trajectory t(parse_gcode("G0 X10\nG1 Y10 F600\n", "c.ngc"), {0.5, 0.1});
  const TrapezoidProfile rapid(0.010, 0.1, 0.5), feed(0.010, 0.01, 0.5);
  EXPECT_NEAR(t.duration_s(), rapid.duration_s() + feed.duration_s(), 1e-15);
  const double t1 = rapid.duration_s();
  EXPECT_NEAR(t.at(t1).position_m.x_m, 0.010, 1e-15);  // the corner, at rest
  EXPECT_NEAR(t.at(t1).velocity_m_s.x_m, 0.0, 1e-15);
  const auto mid = t.at(t1 + 0.5 * feed.duration_s());
  EXPECT_NEAR(mid.position_m.y_m, 0.005, 1e-15);
  EXPECT_NEAR(mid.velocity_m_s.y_m, 0.01, 1e-15);
  EXPECT_NEAR(mid.velocity_m_s.x_m, 0.0, 1e-15);
  const auto rapid_mid = t.at(0.5 * t1);
  EXPECT_NEAR(rapid_mid.position_m.x_m, 0.005, 1e-15);
  EXPECT_NEAR(rapid_mid.velocity_m_s.x_m, rapid.speed_at(0.5 * t1), 1e-15);
  EXPECT_NEAR(t.at(99.0).position_m.y_m, 0.010, 0.0);
  EXPECT_EQ(t.at(99.0).velocity_m_s.y_m, 0.0);
  // Speed along an arc is the profile's, its direction the tangent.
  const Trajectory arc(parse_gcode("G0 X10\nG3 X-10 Y0 I-10 F600\n", "a.ngc"), {0.5, 0.1});
  const TrapezoidProfile half(0.010 * pi, 0.01, 0.5);
  const auto top = arc.at(TrapezoidProfile(0.010, 0.1, 0.5).duration_s() + 0.5 * half.duration_s());
  EXPECT_NEAR(top.position_m.x_m, 0.0, 1e-15);
  EXPECT_NEAR(top.position_m.y_m, 0.010, 1e-15);
  EXPECT_NEAR(top.velocity_m_s.x_m, -0.01, 1e-15);
  EXPECT_NEAR(top.velocity_m_s.y_m, 0.0, 1e-15);
}

TEST(Trajectory, BeyondTravelNamesTheLine) {
  const Trajectory t(parse_gcode("G1 X0 Y60 F600\nG1 X60\nG3 X-60 Y60 I-60 J0\n", "b.ngc"), {});
  EXPECT_EQ(error_of([&] { t.check_travel(Axis::x, -0.1, 0.1); }), "");
  EXPECT_EQ(error_of([&] { t.check_travel(Axis::y, -0.1, 0.1); }),
            "b.ngc:3: this move takes Y to 120 mm, 20 mm beyond the axis's travel [-100, 100] mm");
  EXPECT_EQ(error_of([&] { t.check_travel(Axis::x, -0.05, 0.1); }),
            "b.ngc:3: this move takes X to -60 mm, 10 mm beyond the axis's travel [-50, 100] mm");
  EXPECT_EQ(error_of([&] { t.check_travel(Axis::z, 0.01, 0.1); }),
            "b.ngc: the program starts at Z = 0, outside the axis's travel [10, 100] mm");
}

TEST(GcodeSource, SamplesTheEndOfEachStepThenHolds) {
  const auto dir = std::filesystem::path(CADMUS_BINARY_DIR) / "tests" / "trajectory";
  std::filesystem::create_directories(dir);
  const auto file = dir / "line.ngc";
  std::ofstream(file) << "G1 X10 F600\n";
  GcodeSourceSpec spec;
  spec.axis = Axis::x;
  auto position = load_gcode_source(file, spec, 0.001);
  spec.quantity = Quantity::velocity;
  auto velocity = load_gcode_source(file, spec, 0.001);
  const TrapezoidProfile f(0.010, 0.01, 0.5);
  for (std::int64_t k : {0, 1, 5, 19, 20, 500, 1000, 1018}) {
    const double t = static_cast<double>(k + 1) * 0.001;
    EXPECT_NEAR(position.sample(k), f.distance_at(t), 1e-15) << k;
    EXPECT_NEAR(velocity.sample(k), f.speed_at(t), 1e-15) << k;
  }
  EXPECT_EQ(position.sample(100000), 0.010);  // held after the program
  EXPECT_EQ(velocity.sample(100000), 0.0);
  spec.travel_max_m = 0.005;
  EXPECT_EQ(error_of([&] { (void)load_gcode_source(file, spec, 0.001); }).find(file.string() + ":1: "),
            0u);
}

}  // namespace
