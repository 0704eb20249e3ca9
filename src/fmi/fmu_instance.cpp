// An FMU instance stepped as a plant (fmu_instance.hpp).
#include "fmu_instance.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include <fmt/core.h>

#include "cadmus/error.hpp"
#include "narrow_types.hpp"

namespace cadmus::fmi {

FmuInstance::FmuInstance(FmuModel& model) : model_(model) {
  const auto& m = model.map;
  reals_ = m.real_start;
  ints_ = m.int_start;
  narrow_ = m.narrow_start;
  shadow_reals_ = reals_;
  shadow_ints_ = ints_;
  shadow_narrow_ = narrow_;
  scratch_reals_.resize(reals_.size());
  scratch_ints_.resize(ints_.size());
  scratch_narrow_.resize(narrow_.size());
  previous_.resize(m.state_slots.size());
  log_.instance = model.options.instance.empty() ? model.md.model_name : model.options.instance;
  FmuSetup setup{model.fmu_name, model.so, model.files.root() / "resources", model.kind, model.options.logging, &log_};
  calls_ = model.md.fmi_version == 2 ? fmi2_calls(model.library.handle, model.md, setup)
                                     : fmi3_calls(model.library.handle, model.md, setup);
  calls_->instantiate();
  if (model_exchange()) {
    me_.emplace(*calls_, m.state_slots.size(), model.md.event_indicators, model.method,
                model.options.event_tolerance_s, model.md.completed_step_needed);
  }
}

void FmuInstance::set(const RefList& list, ValueType type) {
  if (list.vr.empty()) return;
  if (held_narrow(type)) {  // packed as an array of the type for the call
    const std::size_t size = size_of(type);
    auto* packed = reinterpret_cast<unsigned char*>(scratch_narrow_.data());
    for (std::size_t i = 0; i < list.slot.size(); ++i) std::memcpy(packed + i * size, &narrow_[list.slot[i]], size);
    calls_->set_narrow(type, list.vr, packed);
    return;
  }
  if (held_as_double(type)) {
    const double* in = &reals_[list.slot[0]];  // in place when the slots follow one another
    if (!list.contiguous) {
      for (std::size_t i = 0; i < list.slot.size(); ++i) scratch_reals_[i] = reals_[list.slot[i]];
      in = scratch_reals_.data();
    }
    if (type == ValueType::real) calls_->set_reals(list.vr, in);
    else calls_->set_int64s(list.vr, in);
    return;
  }
  const std::int32_t* in = &ints_[list.slot[0]];
  if (!list.contiguous) {
    for (std::size_t i = 0; i < list.slot.size(); ++i) scratch_ints_[i] = ints_[list.slot[i]];
    in = scratch_ints_.data();
  }
  if (type == ValueType::integer) calls_->set_integers(list.vr, in);
  else calls_->set_booleans(list.vr, in);
}

void FmuInstance::set_all(Typed& typed) {
  for (const auto t : typed.used) set(typed.of(t), t);
}

void FmuInstance::get(const RefList& list, ValueType type) {
  if (list.vr.empty()) return;
  if (held_narrow(type)) {
    const std::size_t size = size_of(type);
    auto* packed = reinterpret_cast<unsigned char*>(scratch_narrow_.data());
    calls_->get_narrow(type, list.vr, packed);
    for (std::size_t i = 0; i < list.slot.size(); ++i) std::memcpy(&narrow_[list.slot[i]], packed + i * size, size);
    return;
  }
  if (held_as_double(type)) {
    double* out = list.contiguous ? &reals_[list.slot[0]] : scratch_reals_.data();
    if (type == ValueType::real) calls_->get_reals(list.vr, out);
    else calls_->get_int64s(list.vr, out);
    if (!list.contiguous) {
      for (std::size_t i = 0; i < list.slot.size(); ++i) reals_[list.slot[i]] = scratch_reals_[i];
    }
    return;
  }
  std::int32_t* out = list.contiguous ? &ints_[list.slot[0]] : scratch_ints_.data();
  if (type == ValueType::integer) calls_->get_integers(list.vr, out);
  else calls_->get_booleans(list.vr, out);
  if (!list.contiguous) {
    for (std::size_t i = 0; i < list.slot.size(); ++i) ints_[list.slot[i]] = scratch_ints_[i];
  }
}

// Whether the value in `slot` of storage for `type` differs from its shadow
// (bit for bit: a NaN set again is no change).
bool FmuInstance::differs(ValueType type, std::size_t slot) const noexcept {
  if (held_as_double(type)) return std::memcmp(&reals_[slot], &shadow_reals_[slot], sizeof(double)) != 0;
  if (held_narrow(type)) return narrow_[slot] != shadow_narrow_[slot];
  return ints_[slot] != shadow_ints_[slot];
}

// Whether any input or parameter differs from what the FMU last got: the
// settable values hold the heads of the buffers (variable_map.cpp).
bool FmuInstance::anything_set() const noexcept {
  const auto& m = model_.map;
  return (m.settable_reals && std::memcmp(reals_.data(), shadow_reals_.data(), m.settable_reals * sizeof(double))) ||
         (m.settable_ints && std::memcmp(ints_.data(), shadow_ints_.data(), m.settable_ints * sizeof(std::int32_t))) ||
         (m.settable_narrow &&
          std::memcmp(narrow_.data(), shadow_narrow_.data(), m.settable_narrow * sizeof(std::uint64_t)));
}

// Which of them: one loop per storage.
bool FmuInstance::changed(const RefList& list, ValueType type) const {
  if (held_as_double(type)) {
    for (const auto s : list.slot) {
      if (std::bit_cast<std::uint64_t>(reals_[s]) != std::bit_cast<std::uint64_t>(shadow_reals_[s])) return true;
    }
    return false;
  }
  for (const auto s : list.slot) {
    if (differs(type, s)) return true;
  }
  return false;
}

bool FmuInstance::changed(const Typed& typed) const {
  for (const auto s : typed.real_slots) {
    if (std::bit_cast<std::uint64_t>(reals_[s]) != std::bit_cast<std::uint64_t>(shadow_reals_[s])) return true;
  }
  for (const auto s : typed.int_slots) {
    if (ints_[s] != shadow_ints_[s]) return true;
  }
  for (const auto s : typed.narrow_slots) {
    if (narrow_[s] != shadow_narrow_[s]) return true;
  }
  return false;
}

// A fixed parameter takes its value at initialisation only (FMI 2.0 section
// 2.2.7, FMI 3.0 section 2.4.7.4): a change afterwards is refused, not dropped.
void FmuInstance::refuse_fixed_changes() const {
  const auto& f = model_.map.fixed;
  if (!changed(f)) return;  // the common case, checked without a name search
  for (const auto& v : model_.map.variables) {
    if (v.kind != plant::Kind::parameter) continue;
    const auto& slots = f.of(v.type).slot;
    if (std::find(slots.begin(), slots.end(), v.slot) == slots.end() || !differs(v.type, v.slot)) continue;
    throw Error(ErrorCode::validation,
                fmt::format("parameter '{}' of the FMU is fixed: it takes a value before the run only "
                            "(the scenario's parameters or --set), not during it",
                            v.name));
  }
}

// Changed inputs and parameters to the FMU: continuous inputs directly;
// discrete inputs and tunable parameters in event mode (Model Exchange). An
// FMU keeps what was set until it is set again (FMI 2.0 section 2.1.7, FMI 3.0
// section 2.2.6), so a value equal to the one it last got is not sent again.
void FmuInstance::push_values() {
  auto& m = model_.map;
  if (!anything_set()) return;  // the common step: nothing for the FMU
  refuse_fixed_changes();
  const bool inputs = changed(m.continuous_inputs, ValueType::real);
  const bool discrete = changed(m.discrete_inputs), tunable = changed(m.tunable);
  if (inputs) set(m.continuous_inputs, ValueType::real);
  if (!model_exchange()) {
    if (discrete) set_all(m.discrete_inputs);
    if (tunable) set_all(m.tunable);
  } else {
    if (inputs) me_->inputs_set();
    if (discrete || tunable) {
      me_->in_event_mode([&] {
        set_all(m.discrete_inputs);
        set_all(m.tunable);
      });
    }
  }
  remember_settable();  // all of it is the FMU's now (a changed fixed one was refused above)
}

void FmuInstance::remember_settable() noexcept {
  const auto& m = model_.map;
  std::copy_n(reals_.begin(), m.settable_reals, shadow_reals_.begin());
  std::copy_n(ints_.begin(), m.settable_ints, shadow_ints_.begin());
  std::copy_n(narrow_.begin(), m.settable_narrow, shadow_narrow_.begin());
}

void FmuInstance::read_values() {
  auto& m = model_.map;
  for (const auto t : m.read.used) get(m.read.of(t), t);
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
  // The FMU's clock starts at its DefaultExperiment startTime; the run's, as
  // every plant's, at 0 (docs/fmi.md "Start time").
  const double t0 = model_.md.default_start_s;
  calls_->now_s = t0;
  calls_->enter_initialization(t0);
  calls_->exit_initialization();
  if (me_) me_->start(t0);
  shadow_reals_ = reals_;
  shadow_ints_ = ints_;
  shadow_narrow_ = narrow_;
  step_index_ = 0;
  read_values();
  if (me_) std::copy(me_->x().begin(), me_->x().end(), previous_.begin());
}

void FmuInstance::reset() {
  calls_->reset();
  if (me_) {
    me_.emplace(*calls_, model_.map.state_slots.size(), model_.md.event_indicators, model_.method,
                model_.options.event_tolerance_s, model_.md.completed_step_needed);
  }
  initialise();
}

void FmuInstance::step() {
  push_values();
  const double h = model_.abi.sample_time_s;
  const int n = static_cast<int>(model_.abi.substeps);
  const auto k = static_cast<double>(step_index_);
  const double t0 = model_.md.default_start_s;
  if (me_) {
    const auto& x = me_->x();
    for (std::size_t i = 0; i < x.size(); ++i) previous_[i] = x[i];  // a few doubles: no memmove call
    for (int j = 1; j <= n; ++j) me_->advance(t0 + (k * n + j) * h / n);
  } else {
    for (int j = 0; j < n; ++j) {
      const double t = t0 + (k * n + j) * h / n;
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
  if (held_narrow(v.type)) return &narrow_[v.slot];
  return held_as_double(v.type) ? static_cast<void*>(&reals_[v.slot]) : static_cast<void*>(&ints_[v.slot]);
}

}  // namespace cadmus::fmi
