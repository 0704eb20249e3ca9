// What a name in a plant file may be: a C++ identifier that is not a keyword
// and not one of the names the generated code itself uses.
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace cadmus::plantdef {

// Empty when `name` is acceptable; otherwise why it is not.
std::string name_problem(std::string_view name);

// Adds every C++ identifier in `code` (a piece of a plant's user code) to `names`:
// what that code may read.
void add_identifiers(std::string_view code, std::set<std::string>& names);

// The closest of `candidates` to `word` within two edits, or "".
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace cadmus::plantdef
