#include "compiler_output.hpp"

#include <array>
#include <sstream>
#include <string_view>

namespace cadmus::plantdef {
namespace {

// GCC's and Clang's context lines: "FILE: In member function '...':",
// "FILE: At global scope:", "In file included from FILE:L," and its
// "                 from FILE:L" continuation lines.
bool is_context(std::string_view line) {
  if (line.starts_with("In file included from ")) return true;
  const auto first = line.find_first_not_of(' ');
  if (first != std::string_view::npos && first > 0 && line.substr(first).starts_with("from ") &&
      line.find('|') == std::string_view::npos) {  // not a source excerpt ("  12 | from")
    return true;
  }
  constexpr std::array<std::string_view, 9> phrases = {
      ": In member function ",   ": In static member function ", ": In function ",
      ": In constructor ",       ": In destructor ",              ": In lambda function",
      ": In instantiation of ",  ": At global scope",             ": In copy constructor "};
  for (auto phrase : phrases) {
    if (line.find(phrase) != std::string_view::npos && line.ends_with(":")) return true;
  }
  return false;
}

}  // namespace

std::string user_diagnostics(const std::string& compiler_output) {
  std::istringstream in(compiler_output);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (is_context(line)) continue;
    out += line;
    out += '\n';
  }
  return out;
}

}  // namespace cadmus::plantdef
