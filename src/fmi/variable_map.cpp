// FMU variables -> plant variables (variable_map.hpp).
#include "variable_map.hpp"

#include "narrow_types.hpp"

namespace cadmus::fmi {
namespace {

plant::Kind kind_of(const ModelVariable& v, bool model_exchange) {
  if (v.variability == Variability::constant) return plant::Kind::constant;
  if (model_exchange && v.is_state) return plant::Kind::state;
  switch (v.causality) {
    case Causality::parameter: return plant::Kind::parameter;
    case Causality::input: return plant::Kind::input;
    case Causality::output: return plant::Kind::output;
    default: return plant::Kind::variable;
  }
}

// An input's or a parameter's range is enforced by Cadmus (plant.hpp: the
// range of what may be set); what the FMU computes is left unbounded.
bool settable(plant::Kind k) { return k == plant::Kind::input || k == plant::Kind::parameter; }

void file(VariableMap& m, const ModelVariable& v, const Exposed& e) {
  switch (e.kind) {
    case plant::Kind::input:
      if (v.type == ValueType::real && v.variability == Variability::continuous) {
        m.continuous_inputs.add(v.value_reference, e.slot);
      } else {
        m.discrete_inputs.of(v.type).add(v.value_reference, e.slot);
      }
      break;
    case plant::Kind::parameter:
      (v.variability == Variability::tunable ? m.tunable : m.fixed).of(v.type).add(v.value_reference, e.slot);
      break;
    case plant::Kind::state: break;  // the state vector is their truth
    default: m.read.of(v.type).add(v.value_reference, e.slot);
  }
}

}  // namespace

void give_slot(VariableMap& m, const ModelVariable& v, Exposed& e) {
  if (held_as_double(v.type)) {
    e.slot = m.reals++;
    m.real_start.push_back(v.start.value_or(0.0));
  } else if (held_narrow(v.type)) {
    e.slot = m.narrow++;
    m.narrow_start.push_back(narrow_slot(v.type, v.start.value_or(0.0)));
  } else {
    e.slot = m.ints++;
    m.int_start.push_back(static_cast<std::int32_t>(v.start.value_or(0.0)));
  }
}

VariableMap map_variables(const ModelDescription& md, bool model_exchange) {
  VariableMap m;
  std::vector<std::size_t> slot_of(md.variables.size(), 0), source;
  for (std::size_t i = 0; i < md.variables.size(); ++i) {
    const auto& v = md.variables[i];
    if (v.causality == Causality::independent) continue;  // time: every record carries it
    if (!v.left_out.empty()) continue;                    // a String or Binary, said at load
    Exposed e{v.name, v.unit, kind_of(v, model_exchange), v.type, -1.0 / 0.0, 1.0 / 0.0, 0};
    if (settable(e.kind)) {
      e.min = v.min;
      e.max = v.max;
    }
    m.variables.push_back(std::move(e));
    source.push_back(i);
  }
  // The settable values (inputs, parameters) take the first slots of each
  // buffer, so that one comparison of that head says whether any was set.
  for (const bool first : {true, false}) {
    for (std::size_t k = 0; k < m.variables.size(); ++k) {
      if (settable(m.variables[k].kind) == first) give_slot(m, md.variables[source[k]], m.variables[k]);
    }
    if (first) m.settable_reals = m.reals, m.settable_ints = m.ints, m.settable_narrow = m.narrow;
  }
  for (std::size_t k = 0; k < m.variables.size(); ++k) {
    slot_of[source[k]] = m.variables[k].slot;
    file(m, md.variables[source[k]], m.variables[k]);
  }
  if (model_exchange) {
    for (const auto s : md.states) m.state_slots.push_back(slot_of[s]);
  }
  for (auto* typed : {&m.discrete_inputs, &m.tunable, &m.fixed, &m.read}) typed->seal();
  return m;
}

}  // namespace cadmus::fmi
