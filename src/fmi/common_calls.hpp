// What the FMI 2 and FMI 3 bindings (fmi2_calls.cpp, fmi3_calls.cpp) do the
// same way: the calls whose C signatures have one shape in both versions
// (an instance alone, or an instance, an array and its length: free, exit
// initialisation, reset, event and continuous-time mode, time, states,
// derivatives, event indicators), resolved and checked once here over a
// version's traits V (its instance type, function types and names). What
// differs in shape (instantiation, initialisation, the typed getters and
// setters, the event update, doStep) stays in each binding.
#pragma once

#include <span>
#include <string>

#include "call_support.hpp"

namespace cadmus::fmi {

template <class V>
class CommonCalls : public FmuCalls {
 public:
  CommonCalls(void* lib, const ModelDescription& md, const FmuSetup& setup) : md_(md), setup_(setup) {
    const std::string every = std::string("every ") + V::name + " interface";
    free_ = resolve<typename V::FreeInstance>(lib, V::free_instance, setup, every.c_str());
    exit_init_ = resolve<typename V::ExitInitialization>(lib, V::exit_initialization, setup, every.c_str());
    reset_ = resolve<typename V::Reset>(lib, V::reset, setup, every.c_str());
    if (setup.kind != InterfaceKind::model_exchange) return;
    const char* me = "Model Exchange";
    enter_event_ = resolve<typename V::EnterEventMode>(lib, V::enter_event_mode, setup, me);
    enter_continuous_ = resolve<typename V::EnterContinuousTimeMode>(lib, V::enter_continuous_time_mode, setup, me);
    set_time_ = resolve<typename V::SetTime>(lib, V::set_time, setup, me);
    set_states_ = resolve<typename V::SetContinuousStates>(lib, V::set_continuous_states, setup, me);
    get_states_ = resolve<typename V::GetContinuousStates>(lib, V::get_continuous_states, setup, me);
    get_derivatives_ = resolve<typename V::GetDerivatives>(lib, V::get_derivatives, setup, me);
    get_indicators_ = resolve<typename V::GetEventIndicators>(lib, V::get_event_indicators, setup, me);
  }
  ~CommonCalls() override {
    if (instance_) free_(instance_);
  }
  CommonCalls(const CommonCalls&) = delete;
  CommonCalls& operator=(const CommonCalls&) = delete;

  std::string_view prefix() const noexcept override { return V::prefix; }
  void exit_initialization() override { check(exit_init_(instance_), V::exit_initialization); }
  void reset() override { check(reset_(instance_), V::reset); }
  void enter_event_mode() override { check(enter_event_(instance_), V::enter_event_mode); }
  void enter_continuous_time_mode() override {
    check(enter_continuous_(instance_), V::enter_continuous_time_mode);
  }
  void set_time(double t) override { check(set_time_(instance_, t), V::set_time); }
  void set_states(std::span<const double> x) override {
    if (!x.empty()) check(set_states_(instance_, x.data(), x.size()), V::set_continuous_states);
  }
  void get_states(std::span<double> x) override {
    if (!x.empty()) check(get_states_(instance_, x.data(), x.size()), V::get_continuous_states);
  }
  void get_derivatives(std::span<double> dx) override {
    if (!dx.empty()) check(get_derivatives_(instance_, dx.data(), dx.size()), V::get_derivatives);
  }
  void get_indicators(std::span<double> z) override {
    if (!z.empty()) check(get_indicators_(instance_, z.data(), z.size()), V::get_event_indicators);
  }

 protected:
  void check(int status, const char* function) const { check_status(status, function, V::prefix, *this, *setup_.log); }

  const ModelDescription& md_;
  FmuSetup setup_;
  typename V::Instance instance_ = nullptr;

 private:
  typename V::FreeInstance* free_ = nullptr;
  typename V::ExitInitialization* exit_init_ = nullptr;
  typename V::Reset* reset_ = nullptr;
  typename V::EnterEventMode* enter_event_ = nullptr;
  typename V::EnterContinuousTimeMode* enter_continuous_ = nullptr;
  typename V::SetTime* set_time_ = nullptr;
  typename V::SetContinuousStates* set_states_ = nullptr;
  typename V::GetContinuousStates* get_states_ = nullptr;
  typename V::GetDerivatives* get_derivatives_ = nullptr;
  typename V::GetEventIndicators* get_indicators_ = nullptr;
};

}  // namespace cadmus::fmi
