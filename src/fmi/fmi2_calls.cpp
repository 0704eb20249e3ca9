// FmuCalls over the FMI 2.0 C API (FMI 2.0.x chapters 2 to 4).
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "common_calls.hpp"
#include "fmi2_api.h"

namespace cadmus::fmi {
namespace {

// FMI 2.0 section 2.1.5: the logger's message is a printf format.
void fmi2_logger(fmi2ComponentEnvironment environment, fmi2String, fmi2Status status, fmi2String category,
                 fmi2String message, ...) {
  static const char* const names[] = {"ok", "warning", "discard", "error", "fatal", "pending"};
  char text[2048];
  va_list args;
  va_start(args, message);
  std::vsnprintf(text, sizeof text, message ? message : "", args);
  va_end(args);
  const int s = status >= fmi2OK && status <= fmi2Pending ? status : fmi2Error;
  static_cast<FmuLog*>(environment)->message(s == fmi2Pending ? 0 : s, names[s], category, text);
}

// A file:// URI of a local path (FMI 2.0 section 2.1.5: fmuResourceLocation).
std::string file_uri(const std::filesystem::path& path) {
  std::string out = "file://";
  for (const unsigned char c : path.string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

// FMI 2's names and types of the calls CommonCalls makes.
struct Fmi2 {
  static constexpr const char* name = "FMI 2";
  static constexpr const char* prefix = "fmi2";
  using Instance = fmi2Component;
  using FreeInstance = fmi2FreeInstanceTYPE;
  using ExitInitialization = fmi2ExitInitializationModeTYPE;
  using Reset = fmi2ResetTYPE;
  using EnterEventMode = fmi2EnterEventModeTYPE;
  using EnterContinuousTimeMode = fmi2EnterContinuousTimeModeTYPE;
  using SetTime = fmi2SetTimeTYPE;
  using SetContinuousStates = fmi2SetContinuousStatesTYPE;
  using GetContinuousStates = fmi2GetContinuousStatesTYPE;
  using GetDerivatives = fmi2GetDerivativesTYPE;
  using GetEventIndicators = fmi2GetEventIndicatorsTYPE;
  static constexpr const char* free_instance = "fmi2FreeInstance";
  static constexpr const char* exit_initialization = "fmi2ExitInitializationMode";
  static constexpr const char* reset = "fmi2Reset";
  static constexpr const char* enter_event_mode = "fmi2EnterEventMode";
  static constexpr const char* enter_continuous_time_mode = "fmi2EnterContinuousTimeMode";
  static constexpr const char* set_time = "fmi2SetTime";
  static constexpr const char* set_continuous_states = "fmi2SetContinuousStates";
  static constexpr const char* get_continuous_states = "fmi2GetContinuousStates";
  static constexpr const char* get_derivatives = "fmi2GetDerivatives";
  static constexpr const char* get_event_indicators = "fmi2GetEventIndicators";
};

class Fmi2Calls final : public CommonCalls<Fmi2> {
 public:
  Fmi2Calls(void* lib, const ModelDescription& md, const FmuSetup& setup) : CommonCalls(lib, md, setup) {
    const char* common = "every FMI 2 interface";
    instantiate_ = resolve<fmi2InstantiateTYPE>(lib, "fmi2Instantiate", setup, common);
    setup_experiment_ = resolve<fmi2SetupExperimentTYPE>(lib, "fmi2SetupExperiment", setup, common);
    enter_init_ = resolve<fmi2EnterInitializationModeTYPE>(lib, "fmi2EnterInitializationMode", setup, common);
    get_real_ = resolve<fmi2GetRealTYPE>(lib, "fmi2GetReal", setup, common);
    get_integer_ = resolve<fmi2GetIntegerTYPE>(lib, "fmi2GetInteger", setup, common);
    get_boolean_ = resolve<fmi2GetBooleanTYPE>(lib, "fmi2GetBoolean", setup, common);
    set_real_ = resolve<fmi2SetRealTYPE>(lib, "fmi2SetReal", setup, common);
    set_integer_ = resolve<fmi2SetIntegerTYPE>(lib, "fmi2SetInteger", setup, common);
    set_boolean_ = resolve<fmi2SetBooleanTYPE>(lib, "fmi2SetBoolean", setup, common);
    if (setup.kind == InterfaceKind::model_exchange) {
      const char* me = "Model Exchange";
      new_discrete_ = resolve<fmi2NewDiscreteStatesTYPE>(lib, "fmi2NewDiscreteStates", setup, me);
      completed_ = resolve<fmi2CompletedIntegratorStepTYPE>(lib, "fmi2CompletedIntegratorStep", setup, me);
    } else {
      do_step_ = resolve<fmi2DoStepTYPE>(lib, "fmi2DoStep", setup, "Co-Simulation");
    }
    callbacks_ = {fmi2_logger, std::calloc, std::free, nullptr, setup.log};
  }

  void instantiate() override {
    const auto type = setup_.kind == InterfaceKind::model_exchange ? fmi2ModelExchange : fmi2CoSimulation;
    instance_ = instantiate_(setup_.log->instance.c_str(), type, md_.token.c_str(),
                             file_uri(setup_.resources).c_str(), &callbacks_, fmi2False,
                             setup_.logging ? fmi2True : fmi2False);
    if (!instance_) {
      std::string text = "fmu '" + setup_.log->instance + "' (" + setup_.fmu_name + "): fmi2Instantiate failed";
      if (!setup_.log->last_error.empty()) text += ": " + setup_.log->last_error;
      throw Error(ErrorCode::load, text);
    }
  }
  void enter_initialization(double start) override {
    check(setup_experiment_(instance_, fmi2False, 0.0, start, fmi2False, 0.0), "fmi2SetupExperiment");
    check(enter_init_(instance_), "fmi2EnterInitializationMode");
  }

  void get_reals(std::span<const std::uint32_t> vr, double* out) override {
    if (!vr.empty()) check(get_real_(instance_, vr.data(), vr.size(), out), "fmi2GetReal");
  }
  void get_integers(std::span<const std::uint32_t> vr, std::int32_t* out) override {
    if (!vr.empty()) check(get_integer_(instance_, vr.data(), vr.size(), out), "fmi2GetInteger");
  }
  void get_booleans(std::span<const std::uint32_t> vr, std::int32_t* out) override {
    if (!vr.empty()) check(get_boolean_(instance_, vr.data(), vr.size(), out), "fmi2GetBoolean");
  }
  void set_reals(std::span<const std::uint32_t> vr, const double* in) override {
    if (!vr.empty()) check(set_real_(instance_, vr.data(), vr.size(), in), "fmi2SetReal");
  }
  void set_integers(std::span<const std::uint32_t> vr, const std::int32_t* in) override {
    if (!vr.empty()) check(set_integer_(instance_, vr.data(), vr.size(), in), "fmi2SetInteger");
  }
  void set_booleans(std::span<const std::uint32_t> vr, const std::int32_t* in) override {
    if (!vr.empty()) check(set_boolean_(instance_, vr.data(), vr.size(), in), "fmi2SetBoolean");
  }

  // FMI 2 has no 64-bit integers: the model description reader never files one.
  void get_int64s(std::span<const std::uint32_t>, double*) override {}
  void set_int64s(std::span<const std::uint32_t>, const double*) override {}
  void get_narrow(ValueType, std::span<const std::uint32_t>, void*) override {}  // FMI 3 types only
  void set_narrow(ValueType, std::span<const std::uint32_t>, const void*) override {}

  EventUpdate update_discrete_states() override {
    fmi2EventInfo info{};
    check(new_discrete_(instance_, &info), "fmi2NewDiscreteStates");
    return {info.newDiscreteStatesNeeded != 0, info.terminateSimulation != 0,
            info.valuesOfContinuousStatesChanged != 0, info.nextEventTimeDefined != 0, info.nextEventTime};
  }
  bool completed_integrator_step(bool& terminate) override {
    fmi2Boolean event = fmi2False, stop = fmi2False;
    check(completed_(instance_, fmi2True, &event, &stop), "fmi2CompletedIntegratorStep");
    terminate = stop != 0;
    return event != 0;
  }
  bool do_step(double t, double h) override {
    check(do_step_(instance_, t, h, fmi2True), "fmi2DoStep");
    return true;
  }

 private:
  fmi2CallbackFunctions callbacks_{};
  fmi2InstantiateTYPE* instantiate_ = nullptr;
  fmi2SetupExperimentTYPE* setup_experiment_ = nullptr;
  fmi2EnterInitializationModeTYPE* enter_init_ = nullptr;
  fmi2GetRealTYPE* get_real_ = nullptr;
  fmi2GetIntegerTYPE* get_integer_ = nullptr;
  fmi2GetBooleanTYPE* get_boolean_ = nullptr;
  fmi2SetRealTYPE* set_real_ = nullptr;
  fmi2SetIntegerTYPE* set_integer_ = nullptr;
  fmi2SetBooleanTYPE* set_boolean_ = nullptr;
  fmi2NewDiscreteStatesTYPE* new_discrete_ = nullptr;
  fmi2CompletedIntegratorStepTYPE* completed_ = nullptr;
  fmi2DoStepTYPE* do_step_ = nullptr;
};

}  // namespace

std::unique_ptr<FmuCalls> fmi2_calls(void* library, const ModelDescription& md, const FmuSetup& setup) {
  return std::make_unique<Fmi2Calls>(library, md, setup);
}

}  // namespace cadmus::fmi
