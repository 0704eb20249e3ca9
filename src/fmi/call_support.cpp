// The FMU's logger output and the failures of its calls.
#include "call_support.hpp"

#include <cstdio>

#include <fmt/core.h>

namespace cadmus::fmi {

void FmuLog::message(int severity, const char* status, const char* category, const char* text) {
  const std::string line = fmt::format("fmu '{}': [{}] {}: {}\n", instance, category ? category : "",
                                       status, text ? text : "");
  std::fputs(line.c_str(), stderr);
  if (severity >= Severity::discard) last_error = text ? text : "";
}

void status_failed(int status, const char* function, std::string_view prefix, const FmuCalls& calls,
                   const FmuLog& log) {
  static const char* const names[] = {"OK", "Warning", "Discard", "Error", "Fatal", "Pending"};
  const char* name = status >= 0 && status <= 5 ? names[status] : "an unknown status";
  std::string text = fmt::format("fmu '{}': {} at t = {:.9g} s returned {}{}", log.instance, function, calls.now_s,
                                 prefix, name);
  if (!log.last_error.empty()) text += ": " + log.last_error;
  throw Error(ErrorCode::model_refused, text);
}

}  // namespace cadmus::fmi
