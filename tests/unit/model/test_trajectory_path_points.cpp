// The programmed path as a polyline (path_points.hpp): it starts at the origin, passes
// every move's programmed end exactly, and its arc points lie on the circle with every
// chord within the stated error of it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/trajectory/path_points.hpp"

namespace {

using namespace cadmus::model::trajectory;

// The sample part's shape in small: a line, a quarter arc counter-clockwise about
// (10, 5) mm, a full circle clockwise about (20, 15) mm, and a rapid home.
const char* program_text =
    "G0 X10 Y0 Z2\n"
    "G1 Z-1 F300\n"
    "G3 X15 Y5 I0 J5\n"
    "G0 X30 Y15\n"
    "G2 X30 Y15 I-10 J0 F1200\n"
    "G0 X0 Y0 Z0\n";

bool same(const Point& a, const Point& b) {
  return a.x_m == b.x_m && a.y_m == b.y_m && a.z_m == b.z_m;
}

// Index of the point equal to p at or after `from`, or npos.
std::size_t find_from(const std::vector<Point>& points, const Point& p, std::size_t from) {
  for (std::size_t i = from; i < points.size(); ++i) {
    if (same(points[i], p)) return i;
  }
  return std::string::npos;
}

TEST(PathPoints, StartsAtTheOriginAndPassesEveryProgrammedEnd) {
  const auto program = parse_gcode(program_text, "t.ngc");
  const auto points = path_points(program, 1e-6);
  ASSERT_FALSE(points.empty());
  EXPECT_TRUE(same(points.front(), Point{})) << "every program starts at the origin";
  std::size_t at = 0;
  for (const auto& m : program.moves) {
    const auto found = find_from(points, m.end, at + 1);
    ASSERT_NE(found, std::string::npos) << "the end of line " << m.line << " is not on the path";
    if (m.kind == MoveKind::linear || m.kind == MoveKind::rapid) {
      EXPECT_EQ(found, at + 1) << "a line is one chord";
    }
    at = found;
  }
  EXPECT_EQ(at, points.size() - 1) << "nothing after the last move";
}

TEST(PathPoints, ArcChordsStayWithinTheErrorOfTheCircle) {
  const auto program = parse_gcode(program_text, "t.ngc");
  for (const double error : {1e-6, 1e-5, 1e-4}) {
    const auto points = path_points(program, error);
    // The full circle: from its start (30, 15) mm round to its end, the same point.
    const Move& circle = program.moves[4];
    ASSERT_EQ(circle.kind, MoveKind::arc_clockwise);
    const Point start = circle.start;
    const auto first = find_from(points, start, 0);
    ASSERT_NE(first, std::string::npos);
    const auto last = find_from(points, start, first + 1);
    ASSERT_NE(last, std::string::npos);
    const double cx = circle.centre_x_m, cy = circle.centre_y_m;
    const double r = std::hypot(start.x_m - cx, start.y_m - cy);
    EXPECT_NEAR(r, 0.010, 1e-12);
    const std::size_t n = last - first;
    // Equal chords of angle 2 pi / n, the fewest that keep the sagitta r (1 - cos(pi / n)) within
    // the error.
    EXPECT_LE(r * (1.0 - std::cos(std::numbers::pi / static_cast<double>(n))), error);
    EXPECT_GT(r * (1.0 - std::cos(std::numbers::pi / static_cast<double>(n - 1))), error)
        << "no more chords than needed";
    for (std::size_t i = first; i <= last; ++i) {
      EXPECT_NEAR(std::hypot(points[i].x_m - cx, points[i].y_m - cy), r, 1e-15) << "on the circle";
      EXPECT_EQ(points[i].z_m, start.z_m);
    }
    // Clockwise: the first chord goes from angle 0 downwards (y falls).
    EXPECT_LT(points[first + 1].y_m, cy);
  }
}

TEST(PathPoints, AShallowErrorStillCutsAnArcAtEveryQuarterTurn) {
  const auto points = path_points(parse_gcode("G0 X10\nG3 X10 Y0 I-10 J0 F600\n", "t.ngc"), 1.0);
  EXPECT_EQ(points.size(), 2u + 4u) << "origin, the arc's start, and four quarter chords";
}

TEST(PathPoints, RefusesAnErrorThatIsNotPositive) {
  const auto program = parse_gcode(program_text, "t.ngc");
  for (const double error : {0.0, -1e-6, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW((void)path_points(program, error), cadmus::Error) << error;
  }
}

}  // namespace
