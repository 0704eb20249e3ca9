// A small G-code subset read into moves (thesis chapter 6: the tool path the
// thesis's test loaded; docs/models/trajectory.md gives the subset).
// Words: G0 rapid, G1 line, G2 clockwise and G3 counter-clockwise arcs in the
// XY plane with the centre I, J relative to the start, X Y Z end points, F
// feed, N line numbers; G17, G21 and G90 are accepted as the only plane, unit
// and distance modes the reader has (XY, millimetres, absolute). Comments are
// "( ... )" and "; ..." to the end of the line.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cadmus::model::trajectory {

struct Point {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
};

enum class MoveKind { rapid, linear, arc_clockwise, arc_counterclockwise };

// One programmed move, in metres and metres per second.
struct Move {
  MoveKind kind = MoveKind::linear;
  Point start;
  Point end;
  double centre_x_m = 0.0;  // arcs: the centre in the XY plane
  double centre_y_m = 0.0;
  double feed_m_s = 0.0;    // G1/G2/G3: the modal F in force; G0: 0 (the rapid rate applies)
  std::size_t line = 0;     // 1-based line of the block in the file
};

// The moves of a program that starts at the origin (0, 0, 0), in file order.
// Moves of zero length are dropped; an arc ending where it starts is a full circle.
struct GcodeProgram {
  std::string file;  // as named in error messages
  std::vector<Move> moves;
};

// Throws cadmus::Error "FILE:LINE:COLUMN: ..." for an unknown or unsupported
// word, a word given twice in a block, a malformed or non-finite number, a
// feed that is not positive, a feed move before any F, an axis word without a
// motion mode, I or J outside an arc, an arc without I and J, an arc whose end
// is not on its circle (radii at start and end differ by more than 1 um plus
// 1e-6 of the radius) or that changes Z.
[[nodiscard]] GcodeProgram parse_gcode(std::string_view text, const std::string& file);

// The file's text through parse_gcode; a file that cannot be read is an
// Error naming it.
[[nodiscard]] GcodeProgram read_gcode_file(const std::filesystem::path& path);

}  // namespace cadmus::model::trajectory
