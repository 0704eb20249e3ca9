#include "names.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace cadmus::plantdef {
namespace {

constexpr std::string_view cpp_keywords[] = {
    "alignas",   "alignof",      "and",         "and_eq",     "asm",          "auto",
    "bitand",    "bitor",        "bool",        "break",      "case",         "catch",
    "char",      "char8_t",      "char16_t",    "char32_t",   "class",        "compl",
    "concept",   "const",        "consteval",   "constexpr",  "constinit",    "const_cast",
    "continue",  "co_await",     "co_return",   "co_yield",   "decltype",     "default",
    "delete",    "do",           "double",      "dynamic_cast", "else",       "enum",
    "explicit",  "export",       "extern",      "false",      "float",        "for",
    "friend",    "goto",         "if",          "inline",     "int",          "long",
    "mutable",   "namespace",    "new",         "noexcept",   "not",          "not_eq",
    "nullptr",   "operator",     "or",          "or_eq",      "private",      "protected",
    "public",    "register",     "reinterpret_cast", "requires", "return",    "short",
    "signed",    "sizeof",       "static",      "static_assert", "static_cast", "struct",
    "switch",    "template",     "this",        "thread_local", "throw",      "true",
    "try",       "typedef",      "typeid",      "typename",   "union",        "unsigned",
    "using",     "virtual",      "void",        "volatile",   "wchar_t",      "while",
    "xor",       "xor_eq",       "final",       "override",   "import",       "module",
    "main"};

// Names the generated code defines for the user's equations.
constexpr std::string_view reserved[] = {"t", "pi", "sgn", "std", "cadmus",
                                                      "step_s", "substep_s", "step_index", "rpm"};

bool is_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string name_problem(std::string_view name) {
  const std::string quoted = "'" + std::string(name) + "'";
  if (!is_identifier(name)) {
    return quoted + " is not a valid C++ name (letters, digits and _, not starting with a digit)";
  }
  if (std::find(std::begin(cpp_keywords), std::end(cpp_keywords), name) != std::end(cpp_keywords)) {
    return quoted + " is a C++ keyword and cannot be used as a name";
  }
  if (std::find(std::begin(reserved), std::end(reserved), name) != std::end(reserved)) {
    return quoted + " is reserved: the equations already use it";
  }
  if (name.back() == '_' || name.substr(0, 2) == "__" ||
      (name[0] == '_' && name.size() > 1 && std::isupper(static_cast<unsigned char>(name[1])))) {
    return quoted + " is reserved: names may not end in _ or start with __ or _ and a capital";
  }
  return {};
}

void add_identifiers(std::string_view code, std::set<std::string>& names) {
  for (std::size_t i = 0; i < code.size();) {
    const auto c = static_cast<unsigned char>(code[i]);
    if (std::isalpha(c) || c == '_') {
      std::size_t j = i;
      while (j < code.size() && (std::isalnum(static_cast<unsigned char>(code[j])) || code[j] == '_')) ++j;
      names.emplace(code.substr(i, j - i));
      i = j;
    } else {
      ++i;
    }
  }
}

std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace cadmus::plantdef
