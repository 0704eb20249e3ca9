#include "diagnostics.hpp"

#include <algorithm>

namespace cadmus::plantdef {

void Diagnostics::error(Location where, std::string message) {
  list_.push_back({where, std::move(message)});
}

std::vector<cadmus::Diagnostic> Diagnostics::data() const {
  std::vector<Diagnostic> sorted = list_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.where.line != b.where.line ? a.where.line < b.where.line
                                        : a.where.column < b.where.column;
  });
  std::vector<cadmus::Diagnostic> out;
  for (const auto& d : sorted) out.push_back({file_, d.where.line, d.where.column, d.message});
  return out;
}

std::string Diagnostics::format() const {
  std::string out;
  for (const auto& d : data()) out += d.text() + "\n";
  return out;
}

}  // namespace cadmus::plantdef
