#include "diagnostics.hpp"

#include <algorithm>

namespace cadmus::plantdef {

void Diagnostics::error(Location where, std::string message) {
  list_.push_back({where, std::move(message)});
}

std::string Diagnostics::format() const {
  std::vector<Diagnostic> sorted = list_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.where.line != b.where.line ? a.where.line < b.where.line
                                        : a.where.column < b.where.column;
  });
  std::string out;
  for (const auto& d : sorted) {
    out += file_ + ":" + std::to_string(d.where.line) + ":" + std::to_string(d.where.column) +
           ": " + d.message + "\n";
  }
  return out;
}

}  // namespace cadmus::plantdef
