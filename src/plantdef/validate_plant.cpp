#include "validate_plant.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "names.hpp"

namespace cadmus::plantdef {
namespace {

bool blank(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

std::string kind_word(plant::Kind k) { return std::string(plant::to_string(k)); }

// Every declared name in one table: each must be a valid, unused C++ name.
void check_names(const PlantSpec& spec, Diagnostics& d) {
  std::map<std::string, std::string> taken;  // name -> "state 'x' (line 4)"
  auto claim = [&](const std::string& name, Location where, const std::string& what) {
    if (const auto problem = name_problem(name); !problem.empty()) {
      d.error(where, problem);
      return;
    }
    const auto [it, fresh] = taken.emplace(name, what + " at line " + std::to_string(where.line));
    if (!fresh) d.error(where, "duplicate name '" + name + "': already declared as " + it->second);
  };
  for (const auto* section : {&spec.states, &spec.inputs, &spec.disturbances, &spec.constants,
                              &spec.parameters, &spec.variables}) {
    for (const auto& decl : *section) claim(decl.name, decl.where, kind_word(decl.kind));
  }
  for (const auto& m : spec.models) claim(m.name, m.where, "model");
  for (const auto& o : spec.outputs) claim(o.declaration.name, o.declaration.where, "output");
}

void check_plant_name(const PlantSpec& spec, Diagnostics& d) {
  if (spec.name.empty()) {
    d.error({1, 1}, "the plant needs a 'name' (a C++ name such as spindle_drive)");
  } else if (const auto problem = name_problem(spec.name); !problem.empty()) {
    d.error(spec.name_at, "plant name " + problem);
  } else if (spec.name.size() > max_plant_name_length) {
    d.error(spec.name_at, "plant name is " + std::to_string(spec.name.size()) +
                              " characters long, above the limit of " +
                              std::to_string(max_plant_name_length) +
                              " (it names the built plant's folder in the cache)");
  }
}

void check_derivatives(const PlantSpec& spec, Diagnostics& d) {
  for (const auto& dv : spec.derivatives) {
    const bool known = std::any_of(spec.states.begin(), spec.states.end(),
                                   [&](const Declaration& s) { return s.name == dv.state; });
    if (!known) {
      d.error(dv.where, "derivative given for '" + dv.state + "', which is not a declared state");
    } else if (dv.expression.present && blank(dv.expression.text)) {
      d.error(dv.expression.where, "empty equation: the derivative of '" + dv.state + "' is empty");
    }
  }
  for (const auto& s : spec.states) {
    const bool has = std::any_of(spec.derivatives.begin(), spec.derivatives.end(),
                                 [&](const Derivative& dv) { return dv.state == s.name; });
    if (!has) d.error(s.where, "state '" + s.name + "' has no derivative in 'derivatives'");
  }
}

void check_solver(const PlantSpec& spec, Diagnostics& d) {
  const auto& s = spec.solver;
  if (s.where.line == 0) {
    d.error({1, 1}, "the plant needs a 'solver' with at least 'step', the sampling period in s");
    return;
  }
  static const std::vector<std::string> methods = {"euler", "heun", "rk4", "abm4", "none"};
  if (std::find(methods.begin(), methods.end(), s.method) == methods.end()) {
    std::string message = "unknown solver method '" + s.method + "'";
    if (const auto hint = closest(s.method, methods); !hint.empty()) {
      message += " (did you mean '" + hint + "'?)";
    }
    d.error(s.method_at, message + "; methods are euler, heun, rk4, abm4, none");
  } else if (s.method == "none" && !spec.states.empty()) {
    d.error(s.method_at, "solver method 'none' is for plants without states; this one has " +
                             std::to_string(spec.states.size()));
  }
}

void check_ranges(const std::vector<Declaration>& section, Diagnostics& d) {
  for (const auto& decl : section) {
    if (decl.min > decl.max) {
      d.error(decl.where, kind_word(decl.kind) + " '" + decl.name + "': min " +
                              std::to_string(decl.min) + " is above max " +
                              std::to_string(decl.max));
      continue;
    }
    for (double v : decl.initial) {
      if (v < decl.min || v > decl.max) {
        d.error(decl.where, kind_word(decl.kind) + " '" + decl.name + "': initial value " +
                                std::to_string(v) + " is outside [min, max]");
        break;
      }
    }
  }
}

void check_code(const Code& c, const std::string& what, Diagnostics& d) {
  if (c.present && blank(c.text)) d.error(c.where, "empty equation: '" + what + "' is empty");
}

void check_outputs_and_models(const PlantSpec& spec, Diagnostics& d) {
  for (const auto& o : spec.outputs) {
    if (o.expression.present && blank(o.expression.text)) {
      d.error(o.expression.where, "empty equation: output '" + o.declaration.name + "' is empty");
    }
  }
  for (const auto& m : spec.models) {
    if (m.type.present && blank(m.type.text)) {
      d.error(m.type.where, "model '" + m.name + "' has an empty type");
    }
  }
}

}  // namespace

void validate_plant(const PlantSpec& spec, Diagnostics& diagnostics) {
  check_plant_name(spec, diagnostics);
  check_names(spec, diagnostics);
  check_derivatives(spec, diagnostics);
  check_solver(spec, diagnostics);
  check_ranges(spec.inputs, diagnostics);
  check_ranges(spec.parameters, diagnostics);
  check_code(spec.algebraic, "algebraic", diagnostics);
  check_code(spec.pre_solve, "pre_solve", diagnostics);
  check_code(spec.post_solve, "post_solve", diagnostics);
  check_outputs_and_models(spec, diagnostics);
}

}  // namespace cadmus::plantdef
