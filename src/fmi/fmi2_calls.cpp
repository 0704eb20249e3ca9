// FmuCalls over the FMI 2.0 C API (FMI 2.0.x chapters 2 to 4).
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "call_support.hpp"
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

class Fmi2Calls final : public FmuCalls {
 public:
  Fmi2Calls(void* lib, const ModelDescription& md, const FmuSetup& setup) : md_(md), setup_(setup) {
    const char* common = "every FMI 2 interface";
    instantiate_ = resolve<fmi2InstantiateTYPE>(lib, "fmi2Instantiate", setup, common);
    free_ = resolve<fmi2FreeInstanceTYPE>(lib, "fmi2FreeInstance", setup, common);
    setup_experiment_ = resolve<fmi2SetupExperimentTYPE>(lib, "fmi2SetupExperiment", setup, common);
    enter_init_ = resolve<fmi2EnterInitializationModeTYPE>(lib, "fmi2EnterInitializationMode", setup, common);
    exit_init_ = resolve<fmi2ExitInitializationModeTYPE>(lib, "fmi2ExitInitializationMode", setup, common);
    reset_ = resolve<fmi2ResetTYPE>(lib, "fmi2Reset", setup, common);
    get_real_ = resolve<fmi2GetRealTYPE>(lib, "fmi2GetReal", setup, common);
    get_integer_ = resolve<fmi2GetIntegerTYPE>(lib, "fmi2GetInteger", setup, common);
    get_boolean_ = resolve<fmi2GetBooleanTYPE>(lib, "fmi2GetBoolean", setup, common);
    set_real_ = resolve<fmi2SetRealTYPE>(lib, "fmi2SetReal", setup, common);
    set_integer_ = resolve<fmi2SetIntegerTYPE>(lib, "fmi2SetInteger", setup, common);
    set_boolean_ = resolve<fmi2SetBooleanTYPE>(lib, "fmi2SetBoolean", setup, common);
    if (setup.kind == InterfaceKind::model_exchange) {
      const char* me = "Model Exchange";
      enter_event_ = resolve<fmi2EnterEventModeTYPE>(lib, "fmi2EnterEventMode", setup, me);
      new_discrete_ = resolve<fmi2NewDiscreteStatesTYPE>(lib, "fmi2NewDiscreteStates", setup, me);
      enter_continuous_ = resolve<fmi2EnterContinuousTimeModeTYPE>(lib, "fmi2EnterContinuousTimeMode", setup, me);
      completed_ = resolve<fmi2CompletedIntegratorStepTYPE>(lib, "fmi2CompletedIntegratorStep", setup, me);
      set_time_ = resolve<fmi2SetTimeTYPE>(lib, "fmi2SetTime", setup, me);
      set_states_ = resolve<fmi2SetContinuousStatesTYPE>(lib, "fmi2SetContinuousStates", setup, me);
      get_states_ = resolve<fmi2GetContinuousStatesTYPE>(lib, "fmi2GetContinuousStates", setup, me);
      get_derivatives_ = resolve<fmi2GetDerivativesTYPE>(lib, "fmi2GetDerivatives", setup, me);
      get_indicators_ = resolve<fmi2GetEventIndicatorsTYPE>(lib, "fmi2GetEventIndicators", setup, me);
    } else {
      do_step_ = resolve<fmi2DoStepTYPE>(lib, "fmi2DoStep", setup, "Co-Simulation");
    }
    callbacks_ = {fmi2_logger, std::calloc, std::free, nullptr, setup.log};
  }
  ~Fmi2Calls() override {
    if (c_) free_(c_);
  }

  std::string_view prefix() const noexcept override { return "fmi2"; }

  void instantiate() override {
    const auto type = setup_.kind == InterfaceKind::model_exchange ? fmi2ModelExchange : fmi2CoSimulation;
    c_ = instantiate_(setup_.log->instance.c_str(), type, md_.token.c_str(), file_uri(setup_.resources).c_str(),
                      &callbacks_, fmi2False, setup_.logging ? fmi2True : fmi2False);
    if (!c_) {
      std::string text = "fmu '" + setup_.log->instance + "' (" + setup_.fmu_name + "): fmi2Instantiate failed";
      if (!setup_.log->last_error.empty()) text += ": " + setup_.log->last_error;
      throw Error(ErrorCode::load, text);
    }
  }
  void enter_initialization(double start) override {
    check(setup_experiment_(c_, fmi2False, 0.0, start, fmi2False, 0.0), "fmi2SetupExperiment");
    check(enter_init_(c_), "fmi2EnterInitializationMode");
  }
  void exit_initialization() override { check(exit_init_(c_), "fmi2ExitInitializationMode"); }
  void reset() override { check(reset_(c_), "fmi2Reset"); }

  void get_reals(std::span<const std::uint32_t> vr, double* out) override {
    if (!vr.empty()) check(get_real_(c_, vr.data(), vr.size(), out), "fmi2GetReal");
  }
  void get_integers(std::span<const std::uint32_t> vr, std::int32_t* out) override {
    if (!vr.empty()) check(get_integer_(c_, vr.data(), vr.size(), out), "fmi2GetInteger");
  }
  void get_booleans(std::span<const std::uint32_t> vr, std::int32_t* out) override {
    if (!vr.empty()) check(get_boolean_(c_, vr.data(), vr.size(), out), "fmi2GetBoolean");
  }
  void set_reals(std::span<const std::uint32_t> vr, const double* in) override {
    if (!vr.empty()) check(set_real_(c_, vr.data(), vr.size(), in), "fmi2SetReal");
  }
  void set_integers(std::span<const std::uint32_t> vr, const std::int32_t* in) override {
    if (!vr.empty()) check(set_integer_(c_, vr.data(), vr.size(), in), "fmi2SetInteger");
  }
  void set_booleans(std::span<const std::uint32_t> vr, const std::int32_t* in) override {
    if (!vr.empty()) check(set_boolean_(c_, vr.data(), vr.size(), in), "fmi2SetBoolean");
  }

  // FMI 2 has no 64-bit integers: the model description reader never files one.
  void get_int64s(std::span<const std::uint32_t>, double*) override {}
  void set_int64s(std::span<const std::uint32_t>, const double*) override {}
  void get_narrow(ValueType, std::span<const std::uint32_t>, void*) override {}  // FMI 3 types only
  void set_narrow(ValueType, std::span<const std::uint32_t>, const void*) override {}

  void enter_event_mode() override { check(enter_event_(c_), "fmi2EnterEventMode"); }
  EventUpdate update_discrete_states() override {
    fmi2EventInfo info{};
    check(new_discrete_(c_, &info), "fmi2NewDiscreteStates");
    return {info.newDiscreteStatesNeeded != 0, info.terminateSimulation != 0,
            info.valuesOfContinuousStatesChanged != 0, info.nextEventTimeDefined != 0, info.nextEventTime};
  }
  void enter_continuous_time_mode() override { check(enter_continuous_(c_), "fmi2EnterContinuousTimeMode"); }
  bool completed_integrator_step(bool& terminate) override {
    fmi2Boolean event = fmi2False, stop = fmi2False;
    check(completed_(c_, fmi2True, &event, &stop), "fmi2CompletedIntegratorStep");
    terminate = stop != 0;
    return event != 0;
  }
  void set_time(double t) override { check(set_time_(c_, t), "fmi2SetTime"); }
  void set_states(std::span<const double> x) override {
    if (!x.empty()) check(set_states_(c_, x.data(), x.size()), "fmi2SetContinuousStates");
  }
  void get_states(std::span<double> x) override {
    if (!x.empty()) check(get_states_(c_, x.data(), x.size()), "fmi2GetContinuousStates");
  }
  void get_derivatives(std::span<double> dx) override {
    if (!dx.empty()) check(get_derivatives_(c_, dx.data(), dx.size()), "fmi2GetDerivatives");
  }
  void get_indicators(std::span<double> z) override {
    if (!z.empty()) check(get_indicators_(c_, z.data(), z.size()), "fmi2GetEventIndicators");
  }

  bool do_step(double t, double h) override {
    check(do_step_(c_, t, h, fmi2True), "fmi2DoStep");
    return true;
  }

 private:
  void check(fmi2Status status, const char* function) const {
    check_status(status, function, "fmi2", *this, *setup_.log);
  }

  const ModelDescription& md_;
  FmuSetup setup_;
  fmi2CallbackFunctions callbacks_{};
  fmi2Component c_ = nullptr;
  fmi2InstantiateTYPE* instantiate_ = nullptr;
  fmi2FreeInstanceTYPE* free_ = nullptr;
  fmi2SetupExperimentTYPE* setup_experiment_ = nullptr;
  fmi2EnterInitializationModeTYPE* enter_init_ = nullptr;
  fmi2ExitInitializationModeTYPE* exit_init_ = nullptr;
  fmi2ResetTYPE* reset_ = nullptr;
  fmi2GetRealTYPE* get_real_ = nullptr;
  fmi2GetIntegerTYPE* get_integer_ = nullptr;
  fmi2GetBooleanTYPE* get_boolean_ = nullptr;
  fmi2SetRealTYPE* set_real_ = nullptr;
  fmi2SetIntegerTYPE* set_integer_ = nullptr;
  fmi2SetBooleanTYPE* set_boolean_ = nullptr;
  fmi2EnterEventModeTYPE* enter_event_ = nullptr;
  fmi2NewDiscreteStatesTYPE* new_discrete_ = nullptr;
  fmi2EnterContinuousTimeModeTYPE* enter_continuous_ = nullptr;
  fmi2CompletedIntegratorStepTYPE* completed_ = nullptr;
  fmi2SetTimeTYPE* set_time_ = nullptr;
  fmi2SetContinuousStatesTYPE* set_states_ = nullptr;
  fmi2GetContinuousStatesTYPE* get_states_ = nullptr;
  fmi2GetDerivativesTYPE* get_derivatives_ = nullptr;
  fmi2GetEventIndicatorsTYPE* get_indicators_ = nullptr;
  fmi2DoStepTYPE* do_step_ = nullptr;
};

}  // namespace

std::unique_ptr<FmuCalls> fmi2_calls(void* library, const ModelDescription& md, const FmuSetup& setup) {
  return std::make_unique<Fmi2Calls>(library, md, setup);
}

}  // namespace cadmus::fmi
