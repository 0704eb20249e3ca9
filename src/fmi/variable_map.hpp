// How an FMU's variables become Cadmus plant variables: kind from causality
// and variability (docs/fmi.md has the table), storage slots in the plant's
// own buffers (doubles for reals, int32 for integers and booleans, a slot of
// its own type for each of FMI 3's other numeric types), and the
// value-reference lists each phase of a step sets or gets in one call.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "model_description.hpp"

namespace cadmus::fmi {

struct Exposed {
  std::string name, unit;
  plant::Kind kind;
  ValueType type;
  double min, max;
  std::size_t slot;  // into the reals (held_as_double), the narrow slots (held_narrow) or the ints
};

// Value references and the slots their values live in, side by side;
// `contiguous` when the slots follow one another, so that a call can read or
// write the buffer in place.
struct RefList {
  std::vector<std::uint32_t> vr;
  std::vector<std::size_t> slot;
  bool contiguous = true;
  void add(std::uint32_t v, std::size_t s) {
    contiguous = contiguous && (slot.empty() || s == slot.back() + 1);
    vr.push_back(v);
    slot.push_back(s);
  }
};

// One RefList per value type, indexed by ValueType; `used` lists the types
// that have any (seal() after the last add), so that what runs every step
// visits only those.
struct Typed {
  std::array<RefList, value_type_count> lists;
  std::vector<ValueType> used;
  // Every slot of the lists, by buffer, for the per-step comparisons.
  std::vector<std::size_t> real_slots, int_slots, narrow_slots;
  RefList& of(ValueType t) { return lists[static_cast<std::size_t>(t)]; }
  [[nodiscard]] const RefList& of(ValueType t) const { return lists[static_cast<std::size_t>(t)]; }
  void seal() {
    used.clear();
    real_slots.clear(), int_slots.clear(), narrow_slots.clear();
    for (int i = 0; i < value_type_count; ++i) {
      const auto t = static_cast<ValueType>(i);
      const auto& slots = of(t).slot;
      if (slots.empty()) continue;
      used.push_back(t);
      auto& into = held_as_double(t) ? real_slots : held_narrow(t) ? narrow_slots : int_slots;
      into.insert(into.end(), slots.begin(), slots.end());
    }
  }
};

struct VariableMap {
  std::vector<Exposed> variables;
  std::size_t reals = 0, ints = 0, narrow = 0;
  // The inputs and parameters hold the first slots of each buffer.
  std::size_t settable_reals = 0, settable_ints = 0, settable_narrow = 0;
  std::vector<double> real_start;       // the buffers' first values
  std::vector<std::int32_t> int_start;
  std::vector<std::uint64_t> narrow_start;
  RefList continuous_inputs;  // reals set in continuous-time mode
  Typed discrete_inputs;      // set in event mode (Model Exchange)
  Typed tunable;              // parameters settable during the run
  Typed fixed;                // parameters settable before initialisation only
  Typed read;                 // got after every step
  std::vector<std::size_t> state_slots;  // continuous state i lives in reals[state_slots[i]]
};

// Model Exchange exposes the continuous states as states; Co-Simulation, which
// hides them, as variables.
VariableMap map_variables(const ModelDescription& md, bool model_exchange);

}  // namespace cadmus::fmi
