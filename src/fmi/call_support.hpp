// What the FMI 2 and FMI 3 bindings share: resolving a function from the
// binary, and turning a status into a failure that names the call.
#pragma once

#include <dlfcn.h>

#include <string>

#include "cadmus/error.hpp"
#include "fmu_calls.hpp"

namespace cadmus::fmi {

// Statuses in the order both standards give them: ok, warning, discard, error, fatal.
enum Severity { ok = 0, warning = 1, discard = 2, error = 3, fatal = 4 };

template <class F>
F* resolve(void* library, const char* name, const FmuSetup& setup, const char* needed_for) {
  auto* f = reinterpret_cast<F*>(dlsym(library, name));
  if (!f) {
    throw Error(ErrorCode::load, setup.fmu_name + ": " + setup.so.filename().string() + " has no function " + name +
                                     " (" + needed_for + " needs it)");
  }
  return f;
}

// The failure of a call that returned discard, error or fatal (or a status
// the standards do not define): "fmu 'ball': fmi2DoStep at t = 0.5 s returned
// fmi2Error: <the FMU's last logged error>".
[[noreturn]] void status_failed(int status, const char* function, std::string_view prefix, const FmuCalls& calls,
                                const FmuLog& log);

// Throws unless `status` is ok or warning. Inline: it follows every call.
inline void check_status(int status, const char* function, std::string_view prefix, const FmuCalls& calls,
                         const FmuLog& log) {
  if (status == Severity::ok || status == Severity::warning) [[likely]] return;
  status_failed(status, function, prefix, calls, log);
}

}  // namespace cadmus::fmi
