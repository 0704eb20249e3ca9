// An FMU instance stepped as a plant (fmu_instance.hpp).
#include "fmu_instance.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/core.h>

#include "cadmus/error.hpp"

namespace cadmus::fmi {

FmuInstance::FmuInstance(FmuModel& model) : model_(model) {
  const auto& m = model.map;
  reals_ = m.real_start;
  ints_ = m.int_start;
  shadow_reals_ = reals_;
  shadow_ints_ = ints_;
  scratch_reals_.resize(reals_.size());
  scratch_ints_.resize(ints_.size());
  previous_.resize(m.state_slots.size());
  log_.instance = model.options.instance.empty() ? model.md.model_name : model.options.instance;
  FmuSetup setup{model.fmu_name, model.so, model.files.root() / "resources", model.kind, model.options.logging, &log_};
  calls_ = model.md.fmi_version == 2 ? fmi2_calls(model.library.handle, model.md, setup)
                                     : fmi3_calls(model.library.handle, model.md, setup);
  calls_->instantiate();
  if (model_exchange()) {
    me_.emplace(*calls_, m.state_slots.size(), model.md.event_indicators, model.method,
                model.options.event_tolerance_s);
  }
}

void FmuInstance::set(const RefList& list, ValueType type) {
  if (list.vr.empty()) return;
  if (held_as_double(type)) {
    for (std::size_t i = 0; i < list.slot.size(); ++i) scratch_reals_[i] = reals_[list.slot[i]];
    if (type == ValueType::real) calls_->set_reals(list.vr, scratch_reals_.data());
    else calls_->set_int64s(list.vr, scratch_reals_.data());
    return;
  }
  for (std::size_t i = 0; i < list.slot.size(); ++i) scratch_ints_[i] = ints_[list.slot[i]];
  if (type == ValueType::integer) calls_->set_integers(list.vr, scratch_ints_.data());
  else calls_->set_booleans(list.vr, scratch_ints_.data());
}

void FmuInstance::set_all(Typed& typed) {
  set(typed.real, ValueType::real);
  set(typed.integer, ValueType::integer);
  set(typed.boolean, ValueType::boolean);
  set(typed.int64, ValueType::int64);
}

void FmuInstance::get(const RefList& list, ValueType type) {
  if (list.vr.empty()) return;
  if (held_as_double(type)) {
    if (type == ValueType::real) calls_->get_reals(list.vr, scratch_reals_.data());
    else calls_->get_int64s(list.vr, scratch_reals_.data());
    for (std::size_t i = 0; i < list.slot.size(); ++i) reals_[list.slot[i]] = scratch_reals_[i];
    return;
  }
  if (type == ValueType::integer) calls_->get_integers(list.vr, scratch_ints_.data());
  else calls_->get_booleans(list.vr, scratch_ints_.data());
  for (std::size_t i = 0; i < list.slot.size(); ++i) ints_[list.slot[i]] = scratch_ints_[i];
}

bool FmuInstance::changed(const Typed& typed) const {
  for (const auto* list : {&typed.real, &typed.int64}) {
    for (const auto s : list->slot) {
      if (std::memcmp(&reals_[s], &shadow_reals_[s], sizeof(double)) != 0) return true;
    }
  }
  for (const auto* list : {&typed.integer, &typed.boolean}) {
    for (const auto s : list->slot) {
      if (ints_[s] != shadow_ints_[s]) return true;
    }
  }
  return false;
}

void FmuInstance::remember(const Typed& typed) {
  for (const auto* list : {&typed.real, &typed.int64}) {
    for (const auto s : list->slot) shadow_reals_[s] = reals_[s];
  }
  for (const auto* list : {&typed.integer, &typed.boolean}) {
    for (const auto s : list->slot) shadow_ints_[s] = ints_[s];
  }
}

// A fixed parameter takes its value at initialisation only (FMI 2.0 section
// 2.2.7, FMI 3.0 section 2.4.7.4): a change afterwards is refused, not dropped.
void FmuInstance::refuse_fixed_changes() const {
  const auto& f = model_.map.fixed;
  std::size_t slot = 0;
  ValueType type = ValueType::real;
  bool differs = false;
  for (const auto* list : {&f.real, &f.int64}) {
    for (const auto s : list->slot) {
      if (!differs && std::memcmp(&reals_[s], &shadow_reals_[s], sizeof(double)) != 0) slot = s, differs = true;
    }
  }
  for (const auto* list : {&f.integer, &f.boolean}) {
    for (const auto s : list->slot) {
      if (!differs && ints_[s] != shadow_ints_[s]) slot = s, differs = true, type = ValueType::integer;
    }
  }
  if (!differs) return;
  for (const auto& v : model_.map.variables) {
    if (v.kind != plant::Kind::parameter || v.slot != slot || held_as_double(v.type) != (type == ValueType::real)) {
      continue;
    }
    throw Error(ErrorCode::validation,
                fmt::format("parameter '{}' of the FMU is fixed: it takes a value before the run only "
                            "(the scenario's parameters or --set), not during it",
                            v.name));
  }
}

// Inputs and changed parameters to the FMU: continuous inputs directly;
// discrete inputs and tunable parameters in event mode (Model Exchange).
void FmuInstance::push_values() {
  auto& m = model_.map;
  refuse_fixed_changes();
  set(m.continuous_inputs, ValueType::real);
  if (!model_exchange()) {
    set_all(m.discrete_inputs);
    if (changed(m.tunable)) set_all(m.tunable);
    remember(m.tunable);
    return;
  }
  me_->inputs_set();
  if (changed(m.discrete_inputs) || changed(m.tunable)) {
    me_->in_event_mode([&] {
      set_all(m.discrete_inputs);
      set_all(m.tunable);
    });
    remember(m.discrete_inputs);
    remember(m.tunable);
  }
}

void FmuInstance::read_values() {
  auto& m = model_.map;
  get(m.read.real, ValueType::real);
  get(m.read.integer, ValueType::integer);
  get(m.read.boolean, ValueType::boolean);
  get(m.read.int64, ValueType::int64);
  if (me_) {
    const auto& x = me_->x();
    for (std::size_t i = 0; i < x.size(); ++i) reals_[m.state_slots[i]] = x[i];
  }
}

void FmuInstance::initialise() {
  auto& m = model_.map;
  set_all(m.fixed);
  set_all(m.tunable);
  set_all(m.discrete_inputs);
  set(m.continuous_inputs, ValueType::real);
  calls_->now_s = 0.0;
  calls_->enter_initialization(0.0);
  calls_->exit_initialization();
  if (me_) me_->start(0.0);
  shadow_reals_ = reals_;
  shadow_ints_ = ints_;
  step_index_ = 0;
  read_values();
  if (me_) std::copy(me_->x().begin(), me_->x().end(), previous_.begin());
}

void FmuInstance::reset() {
  calls_->reset();
  if (me_) {
    me_.emplace(*calls_, model_.map.state_slots.size(), model_.md.event_indicators, model_.method,
                model_.options.event_tolerance_s);
  }
  initialise();
}

void FmuInstance::step() {
  push_values();
  const double h = model_.abi.sample_time_s;
  const int n = static_cast<int>(model_.abi.substeps);
  const auto k = static_cast<double>(step_index_);
  if (me_) {
    std::copy(me_->x().begin(), me_->x().end(), previous_.begin());
    for (int j = 1; j <= n; ++j) me_->advance((k * n + j) * h / n);
  } else {
    for (int j = 0; j < n; ++j) {
      const double t = (k * n + j) * h / n;
      calls_->now_s = t;
      if (!calls_->do_step(t, h / n)) {
        throw Error(ErrorCode::model_refused,
                    fmt::format("fmu '{}' asked to terminate the simulation at t = {:.9g} s", log_.instance, t + h / n));
      }
    }
  }
  ++step_index_;
  read_values();
}

void FmuInstance::refresh_outputs() {
  push_values();
  read_values();
}

void FmuInstance::states_edited() {
  if (!me_) return;
  auto& x = me_->x();
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = reals_[model_.map.state_slots[i]];
  me_->states_edited();
  read_values();
}

std::int32_t FmuInstance::non_finite_state() const noexcept {
  if (!me_) return -1;
  const auto& slots = model_.map.state_slots;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!std::isfinite(reals_[slots[i]])) return static_cast<std::int32_t>(i);
  }
  return -1;
}

void* FmuInstance::address(std::uint32_t variable) noexcept {
  const auto& v = model_.map.variables[variable];
  return held_as_double(v.type) ? static_cast<void*>(&reals_[v.slot]) : static_cast<void*>(&ints_[v.slot]);
}

}  // namespace cadmus::fmi
