// Problems found in a plant file, each with the line and column where the
// user can fix it, printed as file:line:column: message (the form compilers
// and editors understand).
#pragma once

#include <string>
#include <vector>

#include "cadmus/error.hpp"

namespace cadmus::plantdef {

struct Location {
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based
};

struct Diagnostic {
  Location where;
  std::string message;
};

class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  void error(Location where, std::string message);
  [[nodiscard]] bool empty() const noexcept { return list_.empty(); }
  [[nodiscard]] const std::vector<Diagnostic>& list() const noexcept { return list_; }
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  // One "file:line:column: message" line per problem, in file order.
  [[nodiscard]] std::string format() const;
  // The same, in file order, as the data a cadmus::Error carries.
  [[nodiscard]] std::vector<cadmus::Diagnostic> data() const;

 private:
  std::string file_;
  std::vector<Diagnostic> list_;
};

}  // namespace cadmus::plantdef
