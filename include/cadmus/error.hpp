// The one exception type Cadmus throws outside the real-time step, with a code
// that says what kind of problem it is, a message that names the culprit and,
// for problems found in a file, each problem as data (file, line, column).
// The codes form a std::error_category, so a caller can compare or map them
// (the command line turns them into its exit codes, docs/cli.md).
#pragma once

#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace cadmus {

enum class ErrorCode {
  invalid_argument = 1,  // a value that can never be right (negative step, NaN coefficient)
  improper_model,        // a model the method cannot represent (improper transfer function)
  size_mismatch,         // two things that must agree in size do not
  file_not_found,        // a file named by the user, a scenario or a plant does not exist
  parse,                 // a file is not what it should be (YAML syntax, a field of the wrong kind)
  validation,            // a file parses, but what it says is wrong (unknown name, out of range)
  compile,               // a plant's equations did not compile
  load,                  // a compiled plant cannot be loaded
  abi_mismatch,          // a compiled plant of another plant ABI version
  link_open,             // the controller link (serial device, pty) cannot be opened
  bind,                  // a socket (UDP link, monitor) cannot be bound
  non_finite_state,      // a state became NaN or infinite
  controller_exit,       // the controller program could not start, or ended the run by exiting
  io,                    // reading or writing a file failed (disk full, permission)
  model_refused,         // a model refused its parameters (its constructor or reset threw)
  state_machine,         // a call out of order (a set after the run ended, a sink after start)
};

// "cadmus"; message(code) says in a few words what the code means.
inline const std::error_category& error_category() noexcept;
inline std::error_code make_error_code(ErrorCode code) noexcept {
  return {static_cast<int>(code), error_category()};
}

// One problem in one file, where the user can fix it.
struct Diagnostic {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
  std::string message;
  // "file:line:column: message", the form compilers and editors understand.
  [[nodiscard]] std::string text() const {
    if (line <= 0) return file + ": " + message;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
  }
};

namespace detail {
inline std::string joined(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += (out.empty() ? "" : "\n") + d.text();
  return out;
}
}  // namespace detail

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  // what() is every diagnostic's text, one a line, as the command line prints them.
  Error(ErrorCode code, std::vector<Diagnostic> diagnostics)
      : std::runtime_error(detail::joined(diagnostics)), code_(code), diagnostics_(std::move(diagnostics)) {}
  [[nodiscard]] ErrorCode code() const noexcept { return code_; }
  [[nodiscard]] std::error_code error_code() const noexcept { return make_error_code(code_); }
  // Empty unless the error came from checking a file.
  [[nodiscard]] const std::vector<Diagnostic>& diagnostics() const noexcept { return diagnostics_; }

 private:
  ErrorCode code_;
  std::vector<Diagnostic> diagnostics_;
};

class ErrorCategory final : public std::error_category {
 public:
  [[nodiscard]] const char* name() const noexcept override { return "cadmus"; }
  [[nodiscard]] std::string message(int code) const override {
    switch (static_cast<ErrorCode>(code)) {
      case ErrorCode::invalid_argument: return "invalid argument";
      case ErrorCode::improper_model: return "improper model";
      case ErrorCode::size_mismatch: return "size mismatch";
      case ErrorCode::file_not_found: return "no such file";
      case ErrorCode::parse: return "file does not parse";
      case ErrorCode::validation: return "file is not valid";
      case ErrorCode::compile: return "plant does not compile";
      case ErrorCode::load: return "plant cannot be loaded";
      case ErrorCode::abi_mismatch: return "plant ABI mismatch";
      case ErrorCode::link_open: return "link cannot be opened";
      case ErrorCode::bind: return "socket cannot be bound";
      case ErrorCode::non_finite_state: return "non-finite state";
      case ErrorCode::controller_exit: return "controller program failed";
      case ErrorCode::io: return "input/output error";
      case ErrorCode::model_refused: return "model refused its parameters";
      case ErrorCode::state_machine: return "call out of order";
    }
    return "unknown cadmus error";
  }
};

// Inline, so header-only users (the solvers, the model library) need no
// library; one instance per program all the same (an inline function's static).
inline const std::error_category& error_category() noexcept {
  static const ErrorCategory category;
  return category;
}

}  // namespace cadmus

template <>
struct std::is_error_code_enum<cadmus::ErrorCode> : std::true_type {};
