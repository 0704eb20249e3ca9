// FmuCalls over the FMI 3.0 C API (FMI 3.0 chapters 2 to 4). Booleans are C
// bools in FMI 3 and int32 in Cadmus's storage: converted through a buffer.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <memory>
#include <vector>

#include "common_calls.hpp"
#include "fmi3_api.h"
#include "narrow_types.hpp"

namespace cadmus::fmi {
namespace {

// fmi3GetFloat32 .. fmi3SetUInt64: the same signature over the type's C type.
template <class T>
using Getter = fmi3Status(fmi3Instance, const fmi3ValueReference[], size_t, T[], size_t);
template <class T>
using Setter = fmi3Status(fmi3Instance, const fmi3ValueReference[], size_t, const T[], size_t);

// Calls `f` with the C type of `t` (held_narrow).
template <class F>
fmi3Status with_type(ValueType t, F&& f) {
  switch (t) {
    case ValueType::float32: return f(float{});
    case ValueType::int8: return f(std::int8_t{});
    case ValueType::uint8: return f(std::uint8_t{});
    case ValueType::int16: return f(std::int16_t{});
    case ValueType::uint16: return f(std::uint16_t{});
    case ValueType::uint32: return f(std::uint32_t{});
    default: return f(std::uint64_t{});
  }
}

void fmi3_logger(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category, fmi3String message) {
  static const char* const names[] = {"ok", "warning", "discard", "error", "fatal"};
  const int s = status >= fmi3OK && status <= fmi3Fatal ? status : fmi3Error;
  static_cast<FmuLog*>(environment)->message(s, names[s], category, message);
}

// FMI 3's names and types of the calls CommonCalls makes.
struct Fmi3 {
  static constexpr const char* name = "FMI 3";
  static constexpr const char* prefix = "fmi3";
  using Instance = fmi3Instance;
  using FreeInstance = fmi3FreeInstanceTYPE;
  using ExitInitialization = fmi3ExitInitializationModeTYPE;
  using Reset = fmi3ResetTYPE;
  using EnterEventMode = fmi3EnterEventModeTYPE;
  using EnterContinuousTimeMode = fmi3EnterContinuousTimeModeTYPE;
  using SetTime = fmi3SetTimeTYPE;
  using SetContinuousStates = fmi3SetContinuousStatesTYPE;
  using GetContinuousStates = fmi3GetContinuousStatesTYPE;
  using GetDerivatives = fmi3GetContinuousStateDerivativesTYPE;
  using GetEventIndicators = fmi3GetEventIndicatorsTYPE;
  static constexpr const char* free_instance = "fmi3FreeInstance";
  static constexpr const char* exit_initialization = "fmi3ExitInitializationMode";
  static constexpr const char* reset = "fmi3Reset";
  static constexpr const char* enter_event_mode = "fmi3EnterEventMode";
  static constexpr const char* enter_continuous_time_mode = "fmi3EnterContinuousTimeMode";
  static constexpr const char* set_time = "fmi3SetTime";
  static constexpr const char* set_continuous_states = "fmi3SetContinuousStates";
  static constexpr const char* get_continuous_states = "fmi3GetContinuousStates";
  static constexpr const char* get_derivatives = "fmi3GetContinuousStateDerivatives";
  static constexpr const char* get_event_indicators = "fmi3GetEventIndicators";
};

class Fmi3Calls final : public CommonCalls<Fmi3> {
 public:
  Fmi3Calls(void* lib, const ModelDescription& md, const FmuSetup& setup) : CommonCalls(lib, md, setup) {
    const char* common = "every FMI 3 interface";
    enter_init_ = resolve<fmi3EnterInitializationModeTYPE>(lib, "fmi3EnterInitializationMode", setup, common);
    get_float64_ = resolve<fmi3GetFloat64TYPE>(lib, "fmi3GetFloat64", setup, common);
    get_int32_ = resolve<fmi3GetInt32TYPE>(lib, "fmi3GetInt32", setup, common);
    get_boolean_ = resolve<fmi3GetBooleanTYPE>(lib, "fmi3GetBoolean", setup, common);
    set_float64_ = resolve<fmi3SetFloat64TYPE>(lib, "fmi3SetFloat64", setup, common);
    set_int32_ = resolve<fmi3SetInt32TYPE>(lib, "fmi3SetInt32", setup, common);
    set_boolean_ = resolve<fmi3SetBooleanTYPE>(lib, "fmi3SetBoolean", setup, common);
    const bool wide = std::any_of(md.variables.begin(), md.variables.end(),
                                  [](const auto& v) { return v.type == ValueType::int64 && v.left_out.empty(); });
    if (wide) {
      get_int64_ = resolve<fmi3GetInt64TYPE>(lib, "fmi3GetInt64", setup, "an Int64 or Enumeration variable");
      set_int64_ = resolve<fmi3SetInt64TYPE>(lib, "fmi3SetInt64", setup, "an Int64 or Enumeration variable");
    }
    for (const auto& v : md.variables) {
      const auto i = static_cast<std::size_t>(v.type);
      if (!held_narrow(v.type) || !v.left_out.empty() || get_narrow_[i]) continue;
      get_names_[i] = std::string("fmi3Get") + fmi3_name(v.type);
      set_names_[i] = std::string("fmi3Set") + fmi3_name(v.type);
      const std::string why = std::string("a ") + fmi3_name(v.type) + " variable";
      get_narrow_[i] = resolve<void>(lib, get_names_[i].c_str(), setup, why.c_str());
      set_narrow_[i] = resolve<void>(lib, set_names_[i].c_str(), setup, why.c_str());
    }
    if (setup.kind == InterfaceKind::model_exchange) {
      const char* me = "Model Exchange";
      instantiate_me_ = resolve<fmi3InstantiateModelExchangeTYPE>(lib, "fmi3InstantiateModelExchange", setup, me);
      update_discrete_ = resolve<fmi3UpdateDiscreteStatesTYPE>(lib, "fmi3UpdateDiscreteStates", setup, me);
      completed_ = resolve<fmi3CompletedIntegratorStepTYPE>(lib, "fmi3CompletedIntegratorStep", setup, me);
    } else {
      const char* cs = "Co-Simulation";
      instantiate_cs_ = resolve<fmi3InstantiateCoSimulationTYPE>(lib, "fmi3InstantiateCoSimulation", setup, cs);
      do_step_ = resolve<fmi3DoStepTYPE>(lib, "fmi3DoStep", setup, cs);
    }
  }
  void instantiate() override {
    // FMI 3.0 section 2.3.1: the resource path is a native path ending in a separator.
    const std::string resources = setup_.resources.string() + "/";
    const char* name = setup_.log->instance.c_str();
    if (setup_.kind == InterfaceKind::model_exchange) {
      instance_ = instantiate_me_(name, md_.token.c_str(), resources.c_str(), false, setup_.logging, setup_.log,
                                  fmi3_logger);
    } else {
      instance_ = instantiate_cs_(name, md_.token.c_str(), resources.c_str(), false, setup_.logging, false, false,
                                  nullptr, 0, setup_.log, fmi3_logger, nullptr);
    }
    if (!instance_) {
      std::string text = "fmu '" + setup_.log->instance + "' (" + setup_.fmu_name + "): fmi3Instantiate" +
                         (setup_.kind == InterfaceKind::model_exchange ? "ModelExchange" : "CoSimulation") + " failed";
      if (!setup_.log->last_error.empty()) text += ": " + setup_.log->last_error;
      throw Error(ErrorCode::load, text);
    }
  }
  void enter_initialization(double start) override {
    check(enter_init_(instance_, false, 0.0, start, false, 0.0), "fmi3EnterInitializationMode");
  }

  void get_reals(std::span<const std::uint32_t> vr, double* out) override {
    if (!vr.empty()) check(get_float64_(instance_, vr.data(), vr.size(), out, vr.size()), "fmi3GetFloat64");
  }
  void get_integers(std::span<const std::uint32_t> vr, std::int32_t* out) override {
    if (!vr.empty()) check(get_int32_(instance_, vr.data(), vr.size(), out, vr.size()), "fmi3GetInt32");
  }
  void get_booleans(std::span<const std::uint32_t> vr, std::int32_t* out) override {
    if (vr.empty()) return;
    size_booleans(vr.size());
    check(get_boolean_(instance_, vr.data(), vr.size(), booleans_.get(), vr.size()), "fmi3GetBoolean");
    for (std::size_t i = 0; i < vr.size(); ++i) out[i] = booleans_[i] ? 1 : 0;
  }
  void set_reals(std::span<const std::uint32_t> vr, const double* in) override {
    if (!vr.empty()) check(set_float64_(instance_, vr.data(), vr.size(), in, vr.size()), "fmi3SetFloat64");
  }
  void set_integers(std::span<const std::uint32_t> vr, const std::int32_t* in) override {
    if (!vr.empty()) check(set_int32_(instance_, vr.data(), vr.size(), in, vr.size()), "fmi3SetInt32");
  }
  void set_booleans(std::span<const std::uint32_t> vr, const std::int32_t* in) override {
    if (vr.empty()) return;
    size_booleans(vr.size());
    for (std::size_t i = 0; i < vr.size(); ++i) booleans_[i] = in[i] != 0;
    check(set_boolean_(instance_, vr.data(), vr.size(), booleans_.get(), vr.size()), "fmi3SetBoolean");
  }

  void get_int64s(std::span<const std::uint32_t> vr, double* out) override {
    if (vr.empty()) return;
    wide_.resize(vr.size());
    check(get_int64_(instance_, vr.data(), vr.size(), wide_.data(), vr.size()), "fmi3GetInt64");
    for (std::size_t i = 0; i < vr.size(); ++i) out[i] = static_cast<double>(wide_[i]);
  }
  void set_int64s(std::span<const std::uint32_t> vr, const double* in) override {
    if (vr.empty()) return;
    wide_.resize(vr.size());
    for (std::size_t i = 0; i < vr.size(); ++i) wide_[i] = static_cast<fmi3Int64>(std::llround(in[i]));
    check(set_int64_(instance_, vr.data(), vr.size(), wide_.data(), vr.size()), "fmi3SetInt64");
  }

  void get_narrow(ValueType t, std::span<const std::uint32_t> vr, void* out) override {
    if (vr.empty()) return;
    const auto i = static_cast<std::size_t>(t);
    check(with_type(t, [&]<class T>(T) {
            return reinterpret_cast<Getter<T>*>(get_narrow_[i])(instance_, vr.data(), vr.size(), static_cast<T*>(out),
                                                                vr.size());
          }),
          get_names_[i].c_str());
  }
  void set_narrow(ValueType t, std::span<const std::uint32_t> vr, const void* in) override {
    if (vr.empty()) return;
    const auto i = static_cast<std::size_t>(t);
    check(with_type(t, [&]<class T>(T) {
            return reinterpret_cast<Setter<T>*>(set_narrow_[i])(instance_, vr.data(), vr.size(),
                                                                static_cast<const T*>(in), vr.size());
          }),
          set_names_[i].c_str());
  }

  EventUpdate update_discrete_states() override {
    fmi3Boolean more = false, stop = false, nominals = false, values = false, defined = false;
    fmi3Float64 next = 0.0;
    check(update_discrete_(instance_, &more, &stop, &nominals, &values, &defined, &next), "fmi3UpdateDiscreteStates");
    return {more, stop, values, defined, next};
  }
  bool completed_integrator_step(bool& terminate) override {
    fmi3Boolean event = false, stop = false;
    check(completed_(instance_, true, &event, &stop), "fmi3CompletedIntegratorStep");
    terminate = stop;
    return event;
  }

  bool do_step(double t, double h) override {
    fmi3Boolean event = false, stop = false, early = false;
    fmi3Float64 last = t;
    check(do_step_(instance_, t, h, true, &event, &stop, &early, &last), "fmi3DoStep");
    return !stop;
  }

 private:
  void size_booleans(std::size_t n) {
    if (n > booleans_size_) {
      booleans_ = std::make_unique<fmi3Boolean[]>(n);
      booleans_size_ = n;
    }
  }
  std::unique_ptr<fmi3Boolean[]> booleans_;  // vector<bool> has no data()
  std::size_t booleans_size_ = 0;
  fmi3InstantiateModelExchangeTYPE* instantiate_me_ = nullptr;
  fmi3InstantiateCoSimulationTYPE* instantiate_cs_ = nullptr;
  fmi3EnterInitializationModeTYPE* enter_init_ = nullptr;
  fmi3GetFloat64TYPE* get_float64_ = nullptr;
  fmi3GetInt32TYPE* get_int32_ = nullptr;
  fmi3GetBooleanTYPE* get_boolean_ = nullptr;
  fmi3SetFloat64TYPE* set_float64_ = nullptr;
  fmi3SetInt32TYPE* set_int32_ = nullptr;
  fmi3SetBooleanTYPE* set_boolean_ = nullptr;
  fmi3GetInt64TYPE* get_int64_ = nullptr;
  fmi3SetInt64TYPE* set_int64_ = nullptr;
  std::vector<fmi3Int64> wide_;
  std::array<void*, value_type_count> get_narrow_{}, set_narrow_{};  // per held_narrow type
  std::array<std::string, value_type_count> get_names_, set_names_;
  fmi3UpdateDiscreteStatesTYPE* update_discrete_ = nullptr;
  fmi3CompletedIntegratorStepTYPE* completed_ = nullptr;
  fmi3DoStepTYPE* do_step_ = nullptr;
};

}  // namespace

std::unique_ptr<FmuCalls> fmi3_calls(void* library, const ModelDescription& md, const FmuSetup& setup) {
  return std::make_unique<Fmi3Calls>(library, md, setup);
}

}  // namespace cadmus::fmi
