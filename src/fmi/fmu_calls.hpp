// One FMU instance behind the same calls for FMI 2.0 and 3.0: what the Model
// Exchange integrator and the Co-Simulation stepper need, each call checked.
// A status of error, fatal or discard throws cadmus::Error with the function's
// name, the time and the FMU's last logged message; a warning is logged only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "model_description.hpp"

namespace cadmus::fmi {

enum class InterfaceKind { model_exchange, co_simulation };

// What an FMU's logger callback says goes to the run's log (stderr), each line
// with the instance name; the last message of status error or worse is kept
// for the failure that follows it.
struct FmuLog {
  std::string instance;
  std::string last_error;
  void message(int severity, const char* status, const char* category, const char* text);
};

struct EventUpdate {
  bool needs_more = false;  // another discrete-state update is needed
  bool terminate = false;
  bool values_changed = false;  // the continuous states jumped
  bool next_time_defined = false;
  double next_time = 0.0;
};

class FmuCalls {
 public:
  virtual ~FmuCalls() = default;
  [[nodiscard]] virtual std::string_view prefix() const noexcept = 0;  // "fmi2" or "fmi3"

  virtual void instantiate() = 0;
  virtual void enter_initialization(double start_s) = 0;
  virtual void exit_initialization() = 0;
  virtual void reset() = 0;

  virtual void get_reals(std::span<const std::uint32_t> vr, double* out) = 0;
  virtual void get_integers(std::span<const std::uint32_t> vr, std::int32_t* out) = 0;
  virtual void get_booleans(std::span<const std::uint32_t> vr, std::int32_t* out) = 0;
  virtual void set_reals(std::span<const std::uint32_t> vr, const double* in) = 0;
  virtual void set_integers(std::span<const std::uint32_t> vr, const std::int32_t* in) = 0;
  virtual void set_booleans(std::span<const std::uint32_t> vr, const std::int32_t* in) = 0;
  // FMI 3 Int64 and Enumeration values, converted from and to doubles.
  virtual void get_int64s(std::span<const std::uint32_t> vr, double* out) = 0;
  virtual void set_int64s(std::span<const std::uint32_t> vr, const double* in) = 0;
  // FMI 3 Float32, Int8, UInt8, Int16, UInt16, UInt32, UInt64 (held_narrow):
  // arrays of the type's own C type.
  virtual void get_narrow(ValueType type, std::span<const std::uint32_t> vr, void* out) = 0;
  virtual void set_narrow(ValueType type, std::span<const std::uint32_t> vr, const void* in) = 0;

  // Model Exchange.
  virtual void enter_event_mode() = 0;
  virtual EventUpdate update_discrete_states() = 0;
  virtual void enter_continuous_time_mode() = 0;
  // True when the FMU asks for an event (a step event); *terminate when it asks to stop.
  virtual bool completed_integrator_step(bool& terminate) = 0;
  virtual void set_time(double t) = 0;
  virtual void set_states(std::span<const double> x) = 0;
  virtual void get_states(std::span<double> x) = 0;
  virtual void get_derivatives(std::span<double> dx) = 0;
  virtual void get_indicators(std::span<double> z) = 0;

  // Co-Simulation: false when the FMU asks to terminate.
  virtual bool do_step(double t, double h) = 0;

  // The time the calls are made at, for messages.
  double now_s = 0.0;
};

struct FmuSetup {
  std::string fmu_name;     // the .fmu, for messages
  std::filesystem::path so; // the binary
  std::filesystem::path resources;
  InterfaceKind kind = InterfaceKind::model_exchange;
  bool logging = false;
  FmuLog* log = nullptr;
};

// Each resolves every function the interface needs from the loaded binary
// (`library`, a dlopen handle) and throws cadmus::Error (load) naming the
// first one missing.
std::unique_ptr<FmuCalls> fmi2_calls(void* library, const ModelDescription& md, const FmuSetup& setup);
std::unique_ptr<FmuCalls> fmi3_calls(void* library, const ModelDescription& md, const FmuSetup& setup);

}  // namespace cadmus::fmi
