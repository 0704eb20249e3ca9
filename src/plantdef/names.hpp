// What a name in a plant file may be: a C++ identifier that is not a keyword
// and not one of the names the generated code itself uses.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cadmus::plantdef {

// Empty when `name` is acceptable; otherwise why it is not.
std::string name_problem(std::string_view name);

// The closest of `candidates` to `word` within two edits, or "".
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace cadmus::plantdef
