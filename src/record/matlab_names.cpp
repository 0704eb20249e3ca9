#include "cadmus/record/matlab_names.hpp"

#include <algorithm>
#include <array>

namespace cadmus::record {

namespace {

// MATLAB's iskeyword list and Octave's additions: neither accepts these as
// variable names.
// clang-format off
constexpr std::array<std::string_view, 40> keywords = {
    "break", "case", "catch", "classdef", "continue", "else", "elseif", "end", "for",
    "function", "global", "if", "otherwise", "parfor", "persistent", "return", "spmd", "switch",
    "try", "while", "do", "until", "unwind_protect", "unwind_protect_cleanup",
    "end_unwind_protect", "end_try_catch", "endfor", "endif", "endwhile", "endfunction",
    "endswitch", "endparfor", "endclassdef", "endenumeration", "endevents", "endmethods",
    "endproperties", "endspmd", "__FILE__", "__LINE__"};
// clang-format on

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_word(char c) { return is_letter(c) || (c >= '0' && c <= '9') || c == '_'; }

bool taken(const std::vector<std::string>& names, std::span<const std::string> reserved,
           const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end() ||
         std::find(reserved.begin(), reserved.end(), name) != reserved.end();
}

}  // namespace

std::string matlab_name(std::string_view name) {
  std::string out;
  bool replacing = false;
  for (const char c : name) {
    if (is_word(c)) {
      out += c;
      replacing = false;
    } else if (!replacing) {
      out += '_';
      replacing = true;
    }
  }
  if (!name.empty() && !is_word(name.front()) && !out.empty()) out.erase(0, 1);
  if (!name.empty() && !is_word(name.back()) && !out.empty() && out.back() == '_') out.pop_back();
  if (out.empty() || !is_letter(out.front())) out.insert(0, "x");
  if (out.size() > matlab_name_max) out.resize(matlab_name_max);
  if (std::find(keywords.begin(), keywords.end(), out) != keywords.end()) out += '_';
  return out;
}

std::vector<std::string> matlab_names(std::span<const std::string> names,
                                      std::span<const std::string> reserved) {
  std::vector<std::string> out;
  for (const std::string& name : names) {
    const std::string base = matlab_name(name);
    std::string candidate = base;
    for (int n = 2; taken(out, reserved, candidate); ++n) {
      const std::string suffix = "_" + std::to_string(n);
      candidate = base.substr(0, matlab_name_max - suffix.size()) + suffix;
    }
    out.push_back(candidate);
  }
  return out;
}

}  // namespace cadmus::record
