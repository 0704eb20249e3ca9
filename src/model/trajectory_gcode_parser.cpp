// The G-code subset reader (gcode_program.hpp): one block per line, modal
// motion mode and feed, every refusal at FILE:LINE:COLUMN.
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "cadmus/error.hpp"
#include "cadmus/model/trajectory/gcode_program.hpp"

namespace cadmus::model::trajectory {
namespace {

constexpr double metres_per_mm = 1e-3;
const char* const known_words = "G0 G1 G2 G3 G17 G21 G90, X Y Z I J F, N";

struct Word {
  char letter;
  double value;
  std::size_t column;  // 1-based
};

class BlockReader {
 public:
  BlockReader(const std::string& file, std::size_t line) : file_(file), line_(line) {}

  [[noreturn]] void fail(std::size_t column, const std::string& message) const {
    throw Error(ErrorCode::invalid_argument,
                file_ + ":" + std::to_string(line_) + ":" + std::to_string(column) + ": " + message);
  }

  // The words of one line, comments removed.
  std::vector<Word> words(std::string_view text) const {
    std::vector<Word> out;
    std::size_t i = 0;
    while (i < text.size()) {
      const char c = text[i];
      if (c == ';') break;
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
        continue;
      }
      if (c == '(') {
        const auto close = text.find(')', i);
        if (close == std::string_view::npos) fail(i + 1, "comment '(' is not closed on its line");
        i = close + 1;
        continue;
      }
      if (!std::isalpha(static_cast<unsigned char>(c))) {
        fail(i + 1, std::string("expected a word (a letter and a number), found '") + c + "'");
      }
      const std::size_t start = i++;
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      std::size_t end = i;
      if (end < text.size() && (text[end] == '+' || text[end] == '-')) ++end;
      while (end < text.size() &&
             (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.')) {
        ++end;
      }
      const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      const std::string_view number = text.substr(i, end - i);
      out.push_back({letter, parse_number(number, letter, start + 1), start + 1});
      i = end;
    }
    return out;
  }

 private:
  double parse_number(std::string_view number, char letter, std::size_t column) const {
    std::string_view digits = number;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size() ||
        !std::isfinite(value)) {
      fail(column, std::string("word '") + letter + "' needs a number, got '" +
                       std::string(number) + "'");
    }
    return value;
  }

  const std::string& file_;
  std::size_t line_;
};

// What one block asks for, each word at most once.
struct Block {
  std::optional<int> motion;  // 0..3
  std::optional<Word> x, y, z, i, j, f;
  std::size_t motion_column = 0;
};

std::string word_text(const Word& w) {
  std::ostringstream s;
  s << w.letter << w.value;
  return s.str();
}

Block read_block(const BlockReader& reader, const std::vector<Word>& words) {
  Block b;
  auto once = [&](std::optional<Word>& slot, const Word& w) {
    if (slot) reader.fail(w.column, std::string("word '") + w.letter + "' given twice in one block");
    slot = w;
  };
  for (const Word& w : words) {
    switch (w.letter) {
      case 'G': {
        // Only a small whole number can be a G word; anything else (G2.5, G1e12)
        // is unknown, and is never converted: a huge value does not fit an int.
        const bool whole = w.value == std::floor(w.value) && std::fabs(w.value) < 1000.0;
        const int g = whole ? static_cast<int>(w.value) : -1;
        if (whole && g >= 0 && g <= 3) {
          if (b.motion) reader.fail(w.column, "two motion modes (G0-G3) in one block");
          b.motion = g;
          b.motion_column = w.column;
        } else if (!(whole && (g == 17 || g == 21 || g == 90))) {
          reader.fail(w.column, "unknown G-code word '" + word_text(w) + "'; this reader knows " +
                                    known_words);
        }
        break;
      }
      case 'X': once(b.x, w); break;
      case 'Y': once(b.y, w); break;
      case 'Z': once(b.z, w); break;
      case 'I': once(b.i, w); break;
      case 'J': once(b.j, w); break;
      case 'F': once(b.f, w); break;
      case 'N': break;  // a block number: no meaning for the path
      default:
        reader.fail(w.column, "unknown G-code word '" + word_text(w) + "'; this reader knows " +
                                  known_words);
    }
  }
  return b;
}

// The parser's modal state: where the tool is, the motion mode, the feed.
class ProgramReader {
 public:
  explicit ProgramReader(const std::string& file) { program_.file = file; }

  void line(std::string_view text, std::size_t number) {
    const BlockReader reader(program_.file, number);
    const Block b = read_block(reader, reader.words(text));
    if (b.f) {
      if (!(b.f->value > 0.0)) reader.fail(b.f->column, "feed F must be positive (mm/min)");
      feed_m_s_ = b.f->value * metres_per_mm / 60.0;
    }
    if (b.motion) motion_ = *b.motion;
    const bool axis_words = b.x || b.y || b.z;
    const bool centre_words = b.i || b.j;
    if (!axis_words && !centre_words) return;
    const Word& first = *(b.x ? b.x : b.y ? b.y : b.z ? b.z : b.i ? b.i : b.j);
    if (!motion_) reader.fail(first.column, "an axis word with no motion mode set (G0, G1, G2 or G3)");
    const bool arc = *motion_ >= 2;
    if (centre_words && !arc) {
      reader.fail((b.i ? b.i : b.j)->column, "I and J belong to arcs (G2, G3) only");
    }
    if (arc && !centre_words) reader.fail(first.column, "an arc (G2, G3) needs its centre: I and/or J");
    if (*motion_ != 0 && feed_m_s_ <= 0.0) {
      reader.fail(b.motion ? b.motion_column : first.column,
                  "a feed move (G1, G2, G3) before any feed F was set");
    }
    Move m;
    m.kind = *motion_ == 0   ? MoveKind::rapid
             : *motion_ == 1 ? MoveKind::linear
             : *motion_ == 2 ? MoveKind::arc_clockwise
                             : MoveKind::arc_counterclockwise;
    m.start = position_;
    m.end = position_;
    if (b.x) m.end.x_m = b.x->value * metres_per_mm;
    if (b.y) m.end.y_m = b.y->value * metres_per_mm;
    if (b.z) m.end.z_m = b.z->value * metres_per_mm;
    m.feed_m_s = *motion_ == 0 ? 0.0 : feed_m_s_;
    m.line = number;
    if (arc) {
      m.centre_x_m = m.start.x_m + (b.i ? b.i->value : 0.0) * metres_per_mm;
      m.centre_y_m = m.start.y_m + (b.j ? b.j->value : 0.0) * metres_per_mm;
      check_arc(reader, m, b.z ? b.z->column : first.column);
    } else if (m.end.x_m == m.start.x_m && m.end.y_m == m.start.y_m && m.end.z_m == m.start.z_m) {
      return;  // no motion
    }
    position_ = m.end;
    program_.moves.push_back(m);
  }

  GcodeProgram take() { return std::move(program_); }

 private:
  static void check_arc(const BlockReader& reader, const Move& m, std::size_t column) {
    if (m.end.z_m != m.start.z_m) {
      reader.fail(column, "an arc must stay in the XY plane: Z changes (helices are not in this subset)");
    }
    const double r0 = std::hypot(m.start.x_m - m.centre_x_m, m.start.y_m - m.centre_y_m);
    const double r1 = std::hypot(m.end.x_m - m.centre_x_m, m.end.y_m - m.centre_y_m);
    if (r0 == 0.0) reader.fail(column, "an arc of radius 0: I and J put the centre at the start");
    if (std::abs(r0 - r1) > 1e-6 + 1e-6 * r0) {
      std::ostringstream s;
      s << "the arc's end is not on its circle: radius " << r0 / metres_per_mm
        << " mm at the start, " << r1 / metres_per_mm << " mm at the end";
      reader.fail(column, s.str());
    }
  }

  GcodeProgram program_;
  Point position_;
  std::optional<int> motion_;
  double feed_m_s_ = 0.0;
};

}  // namespace

GcodeProgram parse_gcode(std::string_view text, const std::string& file) {
  ProgramReader reader(file);
  std::size_t number = 0;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    reader.line(line, ++number);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return reader.take();
}

GcodeProgram read_gcode_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error(ErrorCode::invalid_argument,
                "G-code file '" + path.string() + "': cannot be read (no such file, or no permission)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_gcode(text.str(), path.string());
}

}  // namespace cadmus::model::trajectory
