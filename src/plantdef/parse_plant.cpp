// plant.yaml -> PlantSpec. Every problem is reported at the node where it
// was written, and parsing goes on so that one run lists them all.
#include "parse_plant.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "names.hpp"
#include "yaml_reader.hpp"
#include "validate_plant.hpp"
#include "value_types.hpp"

namespace cadmus::plantdef {
namespace {

using plant::Kind;

const std::vector<std::string> top_fields = {
    "name",      "description", "solver",    "includes",    "states",     "inputs",
    "disturbances", "constants", "parameters", "variables", "models",     "algebraic",
    "pre_solve", "derivatives", "post_solve", "outputs"};

std::vector<std::string> fields_for(Kind kind) {
  switch (kind) {
    case Kind::state:
    case Kind::disturbance:
      return {"initial", "unit", "description"};
    case Kind::input:
      return {"initial", "unit", "description", "min", "max"};
    case Kind::constant:
      return {"value", "type", "length", "unit", "description"};
    case Kind::parameter:
      return {"value", "type", "length", "unit", "description", "min", "max"};
    case Kind::variable:
      return {"initial", "type", "length", "unit", "description"};
    case Kind::output:
      return {"expr", "unit", "description"};
  }
  return {};
}

std::string kind_word(Kind kind) { return std::string(plant::to_string(kind)); }

class Parser : private YamlReader {
 public:
  using YamlReader::YamlReader;

  void parse(const YAML::Node& root, PlantSpec& spec);

 private:

  void parse_solver(const YAML::Node& n, Solver& s);
  void parse_includes(const YAML::Node& n, std::vector<std::string>& out);
  void parse_section(const YAML::Node& n, Kind kind, std::vector<Declaration>& out);
  Declaration parse_declaration(const YAML::Node& key, const YAML::Node& value, Kind kind);
  void parse_values(const YAML::Node& n, const YAML::Node* length, Declaration& d);
  std::optional<std::size_t> array_length(const YAML::Node& n, const std::string& context);
  void check_total(const PlantSpec& spec, const YAML::Node& root);
  void parse_models(const YAML::Node& n, std::vector<ModelDeclaration>& out);
  void parse_derivatives(const YAML::Node& n, std::vector<Derivative>& out);
  void parse_outputs(const YAML::Node& n, std::vector<Output>& out);

};

void Parser::parse(const YAML::Node& root, PlantSpec& spec) {
  if (!root.IsMap()) {
    error(root, "a plant file must be a mapping with name, states, derivatives, ...");
    return;
  }
  check_fields(root, top_fields, "the plant");
  if (const auto n = root["name"]) {
    spec.name_at = at(n);
    if (auto s = scalar(n, "name")) spec.name = *s;
  }
  if (const auto n = root["description"]) {
    if (auto s = scalar(n, "description")) spec.description = *s;
  }
  if (const auto n = root["solver"]) parse_solver(n, spec.solver);
  if (const auto n = root["includes"]) parse_includes(n, spec.includes);
  if (const auto n = root["states"]) parse_section(n, Kind::state, spec.states);
  if (const auto n = root["inputs"]) parse_section(n, Kind::input, spec.inputs);
  if (const auto n = root["disturbances"]) parse_section(n, Kind::disturbance, spec.disturbances);
  if (const auto n = root["constants"]) parse_section(n, Kind::constant, spec.constants);
  if (const auto n = root["parameters"]) parse_section(n, Kind::parameter, spec.parameters);
  if (const auto n = root["variables"]) parse_section(n, Kind::variable, spec.variables);
  if (const auto n = root["models"]) parse_models(n, spec.models);
  if (const auto n = root["derivatives"]) parse_derivatives(n, spec.derivatives);
  if (const auto n = root["outputs"]) parse_outputs(n, spec.outputs);
  if (const auto n = root["algebraic"]) spec.algebraic = code(n, "algebraic");
  if (const auto n = root["pre_solve"]) spec.pre_solve = code(n, "pre_solve");
  if (const auto n = root["post_solve"]) spec.post_solve = code(n, "post_solve");
  check_total(spec, root);
}

// A `length` within max_array_length, or nullopt with the problem named there.
std::optional<std::size_t> Parser::array_length(const YAML::Node& n, const std::string& context) {
  const auto text = scalar(n, "length of " + context);
  if (!text) return std::nullopt;
  std::string problem;
  const auto v = parse_value(*text, plant::Type::u64, problem);
  if (!v || *v < 1) {
    error(n, "length of " + context + " must be a positive integer, got '" + *text + "'");
    return std::nullopt;
  }
  if (*v > static_cast<double>(max_array_length)) {
    error(n, "length of " + context + " is " + *text + ", above the limit of " +
                 std::to_string(max_array_length) + " elements an array may have");
    return std::nullopt;
  }
  return static_cast<std::size_t>(*v);
}

// Arrays each within their limit can still add up to more than a plant holds.
void Parser::check_total(const PlantSpec& spec, const YAML::Node& root) {
  std::size_t total = spec.outputs.size();
  for (const auto* section : {&spec.states, &spec.inputs, &spec.disturbances, &spec.constants,
                              &spec.parameters, &spec.variables}) {
    for (const auto& d : *section) total += d.length;
  }
  if (total > max_plant_values) {
    error(root, "the plant declares " + std::to_string(total) + " values, above the limit of " +
                    std::to_string(max_plant_values) + " (every element of every array counts)");
  }
}

void Parser::parse_solver(const YAML::Node& n, Solver& s) {
  s.where = at(n);
  if (!expect_map(n, "solver")) return;
  check_fields(n, {"method", "step", "substeps"}, "solver");
  if (const auto m = n["method"]) {
    s.method_at = at(m);
    if (auto v = scalar(m, "solver method")) s.method = *v;
  }
  if (const auto h = n["step"]) {
    if (auto v = number(h, "solver step")) {
      s.step_s = *v;
      if (!(*v > 0.0) || !std::isfinite(*v)) {
        error(h, "solver step must be a positive, finite time in seconds, got " + h.Scalar());
      } else if (*v > max_step_s) {
        error(h, "solver step " + h.Scalar() + " s is above the limit of 1e7 s (about 116 days)");
      }
    }
  } else {
    error(n, "solver needs 'step', the sampling period in seconds");
  }
  if (const auto k = n["substeps"]) {
    if (auto v = positive_integer(k, "solver substeps")) s.substeps = *v;
  }
}

void Parser::parse_includes(const YAML::Node& n, std::vector<std::string>& out) {
  if (!n.IsSequence()) {
    error(n, "includes must be a list of header paths, e.g. [cadmus/model/torque_envelope_a.hpp]");
    return;
  }
  for (const auto& item : n) {
    const auto path = scalar(item, "an include");
    if (!path) continue;
    if (path->empty() || path->find_first_of("\"<>\n ") != std::string::npos) {
      error(item, "include '" + *path + "' must be a bare header path, without quotes or brackets");
      continue;
    }
    out.push_back(*path);
  }
}

void Parser::parse_section(const YAML::Node& n, Kind kind, std::vector<Declaration>& out) {
  if (!expect_map(n, kind_word(kind) + "s")) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    out.push_back(parse_declaration(it->first, it->second, kind));
  }
}

Declaration Parser::parse_declaration(const YAML::Node& key, const YAML::Node& value, Kind kind) {
  Declaration d;
  d.name = key.Scalar();
  d.where = at(key);
  d.kind = kind;
  const std::string context = kind_word(kind) + " '" + d.name + "'";
  const bool has_value = kind != Kind::state && kind != Kind::input && kind != Kind::disturbance;
  const char* value_field = kind == Kind::constant || kind == Kind::parameter ? "value" : "initial";
  if (!value.IsMap()) {  // shorthand: `theta: 0.5` is `theta: {initial: 0.5}`
    if (!value.IsNull()) parse_values(value, nullptr, d);
    return d;
  }
  check_fields(value, fields_for(kind), context);
  if (const auto u = value["unit"]) d.unit = scalar(u, "unit of " + context).value_or("");
  if (const auto s = value["description"]) {
    d.description = scalar(s, "description of " + context).value_or("");
  }
  if (const auto t = value["type"]; t && has_value) {
    if (const auto name = scalar(t, "type of " + context)) {
      if (const auto type = parse_type(*name)) {
        d.type = *type;
      } else {
        std::string message = "unknown type '" + *name + "' for " + context;
        if (const auto hint = type_alias(*name); !hint.empty()) {
          message += " (did you mean '" + hint + "'?)";
        } else if (const auto hint = closest(*name, type_names()); !hint.empty()) {
          message += " (did you mean '" + hint + "'?)";
        }
        error(t, message + "; types are float, double, int8..int64, uint8..uint64");
      }
    }
  }
  const YAML::Node length = value["length"];
  if (const auto v = value[value_field]) {
    parse_values(v, length ? &length : nullptr, d);
  } else if (length) {
    if (auto n = array_length(length, context)) {
      d.length = *n;
      d.is_array = true;
      d.initial.assign(d.length, 0.0);
    }
  }
  if (const auto lo = value["min"]) d.min = number(lo, "min of " + context).value_or(d.min);
  if (const auto hi = value["max"]) d.max = number(hi, "max of " + context).value_or(d.max);
  return d;
}

// A scalar for a scalar, a list for an array; `length`, when given, must match.
void Parser::parse_values(const YAML::Node& n, const YAML::Node* length, Declaration& d) {
  const std::string context = kind_word(d.kind) + " '" + d.name + "'";
  std::optional<std::size_t> declared;
  if (length) declared = array_length(*length, context);
  std::vector<YAML::Node> items;
  if (n.IsSequence()) {
    for (const auto& item : n) items.push_back(item);
    d.is_array = true;
    if (items.size() > max_array_length) {
      error(n, context + " has " + std::to_string(items.size()) + " values, above the limit of " +
                   std::to_string(max_array_length) + " elements an array may have");
      return;
    }
    if (declared && *declared != items.size()) {
      error(n, "array length mismatch: " + context + " has length " + std::to_string(*declared) +
                   " but " + std::to_string(items.size()) + " values");
    }
  } else if (n.IsScalar()) {
    if (declared) {
      error(n, "type mismatch: " + context + " is an array of length " +
                   std::to_string(*declared) + "; give its values as a list");
    }
    items.push_back(n);
  } else {
    error(n, "type mismatch: the value of " + context + " must be a number or a list of numbers");
    return;
  }
  if (d.is_array && items.empty()) error(n, context + " is an empty array");
  d.length = items.size();
  d.initial.clear();
  for (const auto& item : items) {
    std::string problem;
    std::optional<double> v;
    if (!item.IsScalar()) {
      problem = "a nested list or mapping is not a number";
    } else {
      v = parse_value(item.Scalar(), d.type, problem);
    }
    if (!v) error(item, "bad initial value for " + context + ": " + problem);
    d.initial.push_back(v.value_or(0.0));
  }
}

void Parser::parse_models(const YAML::Node& n, std::vector<ModelDeclaration>& out) {
  if (!expect_map(n, "models")) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    ModelDeclaration m;
    m.name = it->first.Scalar();
    m.where = at(it->first);
    const std::string context = "model '" + m.name + "'";
    if (!it->second.IsMap()) {
      error(it->second, context + " must be a mapping with 'type' and 'init'");
      continue;
    }
    check_fields(it->second, {"type", "init", "description"}, context);
    if (const auto t = it->second["type"]) {
      m.type = code(t, "type of " + context);
    } else {
      error(it->first, context + " needs 'type', the C++ type to construct");
    }
    if (const auto i = it->second["init"]) m.init = code(i, "init of " + context);
    out.push_back(m);
  }
}

void Parser::parse_derivatives(const YAML::Node& n, std::vector<Derivative>& out) {
  if (!expect_map(n, "derivatives")) return;
  std::set<std::string> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    Derivative dv;
    dv.state = it->first.Scalar();
    dv.where = at(it->first);
    if (!seen.insert(dv.state).second) {
      error(it->first, "duplicate derivative for state '" + dv.state + "'");
      continue;
    }
    dv.expression = code(it->second, "the derivative of '" + dv.state + "'");
    out.push_back(dv);
  }
}

void Parser::parse_outputs(const YAML::Node& n, std::vector<Output>& out) {
  if (!expect_map(n, "outputs")) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    Output o;
    o.declaration.name = it->first.Scalar();
    o.declaration.where = at(it->first);
    o.declaration.kind = Kind::output;
    o.declaration.initial = {0.0};
    const std::string context = "output '" + o.declaration.name + "'";
    if (it->second.IsMap()) {
      check_fields(it->second, fields_for(Kind::output), context);
      if (const auto e = it->second["expr"]) {
        o.expression = code(e, "expr of " + context);
      } else {
        error(it->first, context + " needs 'expr', the C++ expression it is computed from");
      }
      if (const auto u = it->second["unit"]) o.declaration.unit = scalar(u, "unit").value_or("");
      if (const auto s = it->second["description"]) {
        o.declaration.description = scalar(s, "description").value_or("");
      }
    } else {
      o.expression = code(it->second, "expr of " + context);
    }
    out.push_back(o);
  }
}

}  // namespace

std::optional<PlantSpec> parse_plant(const std::filesystem::path& file, Diagnostics& diagnostics) {
  auto document = load_yaml(file, "plant file", diagnostics);
  if (!document) return std::nullopt;
  PlantSpec spec;
  spec.file = file.string();
  Parser parser(std::move(document->lines), diagnostics);
  parser.parse(document->root, spec);
  return spec;
}

bool check_plant(const std::filesystem::path& file, Diagnostics& diagnostics, PlantSpec& spec) {
  auto parsed = parse_plant(file, diagnostics);
  if (!parsed) return false;
  validate_plant(*parsed, diagnostics);
  spec = std::move(*parsed);
  return diagnostics.empty();
}

}  // namespace cadmus::plantdef
