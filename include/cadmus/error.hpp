// The one exception type Cadmus throws outside the real-time step, with a code
// that says what kind of problem it is and a message that names the culprit.
#pragma once

#include <stdexcept>
#include <string>

namespace cadmus {

enum class ErrorCode {
  invalid_argument,  // a value that can never be right (negative step, NaN coefficient)
  improper_model,    // a model the method cannot represent (improper transfer function)
  size_mismatch,     // two things that must agree in size do not
};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  [[nodiscard]] ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace cadmus
