// modelDescription.xml read with pugixml: one reader per FMI version over the
// same ModelDescription. Every refusal names the .fmu, the file and its line.
#include "model_description.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/core.h>

#include "cadmus/error.hpp"
#include "narrow_types.hpp"

namespace cadmus::fmi {
namespace {

struct DeclaredType {
  std::string unit;
  std::optional<double> min, max;
};

class Reader {
 public:
  Reader(std::string text, std::string where) : text_(std::move(text)), where_(std::move(where)) {}

  [[noreturn]] void fail(const pugi::xml_node& at, const std::string& what, ErrorCode code = ErrorCode::validation) const {
    const auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(at.offset_debug(), 0));
    const auto line = 1 + std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(std::min(offset, text_.size())), '\n');
    throw Error(code, fmt::format("{}:{}: {}", where_, line, what));
  }
  [[noreturn]] void fail(const std::string& what, ErrorCode code = ErrorCode::validation) const {
    throw Error(code, where_ + ": " + what);
  }

  double number(const pugi::xml_node& n, const char* attribute) const {
    const std::string text = n.attribute(attribute).value();
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') {
      fail(n, fmt::format("attribute {}='{}' of '{}' is not a number", attribute, text, n.attribute("name").value()));
    }
    return v;
  }
  std::optional<double> optional_number(const pugi::xml_node& n, const char* attribute) const {
    if (!n.attribute(attribute)) return std::nullopt;
    return number(n, attribute);
  }
  std::uint32_t reference(const pugi::xml_node& n, const char* attribute) const {
    if (!n.attribute(attribute)) fail(n, fmt::format("'{}' has no {}", n.attribute("name").value(), attribute));
    const double v = number(n, attribute);
    if (v < 0 || v > 4294967295.0 || v != std::floor(v)) {
      fail(n, fmt::format("{}='{}' is not a whole number from 0 to 2^32-1", attribute, n.attribute(attribute).value()));
    }
    return static_cast<std::uint32_t>(v);
  }
  std::optional<double> start(const pugi::xml_node& n, ValueType type) const {
    if (!n.attribute("start")) return std::nullopt;
    if (type != ValueType::boolean) return number(n, "start");
    const std::string s = n.attribute("start").value();
    if (s == "true" || s == "1") return 1.0;
    if (s == "false" || s == "0") return 0.0;
    fail(n, fmt::format("start='{}' of boolean '{}' is neither true nor false", s, n.attribute("name").value()));
  }

  std::string text_;
  std::string where_;
};

Causality causality_of(const Reader& r, const pugi::xml_node& n, int version) {
  const std::string c = n.attribute("causality") ? n.attribute("causality").value() : "local";
  if (c == "parameter") return Causality::parameter;
  if (c == "calculatedParameter") return Causality::calculated_parameter;
  if (c == "input") return Causality::input;
  if (c == "output") return Causality::output;
  if (c == "local") return Causality::local;
  if (c == "independent") return Causality::independent;
  if (c == "structuralParameter" && version == 3) {
    r.fail(n, fmt::format("'{}' is a structural parameter: FMI 3 structural parameters (and the "
                          "configuration mode they need) are not supported",
                          n.attribute("name").value()));
  }
  r.fail(n, fmt::format("'{}' has an unknown causality '{}'", n.attribute("name").value(), c));
}

Variability variability_of(const Reader& r, const pugi::xml_node& n, ValueType type) {
  const bool floating = type == ValueType::real || type == ValueType::float32;
  const char* fallback = floating ? "continuous" : "discrete";
  const std::string v = n.attribute("variability") ? n.attribute("variability").value() : fallback;
  if (v == "constant") return Variability::constant;
  if (v == "fixed") return Variability::fixed;
  if (v == "tunable") return Variability::tunable;
  if (v == "discrete") return Variability::discrete;
  if (v == "continuous") return Variability::continuous;
  r.fail(n, fmt::format("'{}' has an unknown variability '{}'", n.attribute("name").value(), v));
}

// unit, min, max: the variable's own, else its declared type's.
void typed_attributes(const Reader& r, const pugi::xml_node& n, const std::map<std::string, DeclaredType>& types,
                      ModelVariable& v) {
  DeclaredType base;
  if (const auto t = n.attribute("declaredType")) {
    const auto it = types.find(t.value());
    if (it == types.end()) r.fail(n, fmt::format("'{}' names an undeclared type '{}'", v.name, t.value()));
    base = it->second;
  }
  v.unit = n.attribute("unit") ? n.attribute("unit").value() : base.unit;
  if (const auto m = r.optional_number(n, "min").value_or(base.min.value_or(NAN)); !std::isnan(m)) v.min = m;
  if (const auto m = r.optional_number(n, "max").value_or(base.max.value_or(NAN)); !std::isnan(m)) v.max = m;
  v.start = r.start(n, v.type);
  if (v.start && (*v.start < v.min || *v.start > v.max)) {
    r.fail(n, fmt::format("'{}': start {:g} is outside its range [{:g}, {:g}]", v.name, *v.start, v.min, v.max));
  }
  // The storage a narrow type is held in bounds it too (UInt8 start="300").
  const auto [lo, hi] = plant::storage_range(plant_type(v.type));
  if (held_narrow(v.type) && v.start && (*v.start < lo || *v.start > hi)) {
    r.fail(n, fmt::format("'{}': start {:g} is outside what a {} holds [{:g}, {:g}]", v.name, *v.start,
                          fmi3_name(v.type), lo, hi));
  }
}

DeclaredType declared(const Reader& r, const pugi::xml_node& n) {
  return {n.attribute("unit").value(), r.optional_number(n, "min"), r.optional_number(n, "max")};
}

void read_interfaces(const pugi::xml_node& root, ModelDescription& md) {
  if (const auto me = root.child("ModelExchange")) {
    md.model_exchange = {true, me.attribute("modelIdentifier").value()};
    md.completed_step_needed = md.fmi_version == 2 ? !me.attribute("completedIntegratorStepNotNeeded").as_bool(false)
                                                   : me.attribute("needsCompletedIntegratorStep").as_bool(false);
  }
  if (const auto cs = root.child("CoSimulation")) md.co_simulation = {true, cs.attribute("modelIdentifier").value()};
  if (const auto de = root.child("DefaultExperiment")) {
    if (de.attribute("stepSize")) md.default_step_s = de.attribute("stepSize").as_double();
    if (de.attribute("stopTime")) md.default_stop_s = de.attribute("stopTime").as_double();
  }
}

// A String (or FMI 3 Binary) variable: refused as an input, which a run would
// have to feed; otherwise kept out of the plant's variables, and said so.
void leave_out(const Reader& r, const pugi::xml_node& n, const char* type, ModelVariable& v) {
  if (v.causality == Causality::input) {
    r.fail(n, fmt::format("'{}' is a {} input: Cadmus inputs are numbers, and {} variables are not supported",
                          v.name, type, type));
  }
  v.left_out = type;
}

// ---- FMI 2.0 ---------------------------------------------------------------

std::optional<ValueType> fmi2_type(const Reader& r, const pugi::xml_node& sv, pugi::xml_node& typed) {
  for (const auto& [element, type] : {std::pair{"Real", ValueType::real}, {"Integer", ValueType::integer},
                                      {"Boolean", ValueType::boolean}, {"Enumeration", ValueType::integer}}) {
    if ((typed = sv.child(element))) return type;
  }
  if ((typed = sv.child("String"))) return std::nullopt;
  r.fail(sv, fmt::format("'{}' has no type element (Real, Integer, Boolean)", sv.attribute("name").value()));
}

void read_fmi2(const Reader& r, const pugi::xml_node& root, ModelDescription& md) {
  md.token = root.attribute("guid").value();
  md.event_indicators = root.attribute("numberOfEventIndicators").as_uint(0);
  std::map<std::string, DeclaredType> types;
  for (const auto& st : root.child("TypeDefinitions").children("SimpleType")) {
    const auto base = st.first_child();
    types[st.attribute("name").value()] = declared(r, base);
  }
  std::vector<int> derivative_of;  // per variable: 1-based index of its state, 0 none
  std::vector<pugi::xml_node> nodes;
  for (const auto& sv : root.child("ModelVariables").children("ScalarVariable")) {
    ModelVariable v;
    v.name = sv.attribute("name").value();
    v.description = sv.attribute("description").value();
    v.value_reference = r.reference(sv, "valueReference");
    pugi::xml_node typed;
    const auto type = fmi2_type(r, sv, typed);
    v.causality = causality_of(r, sv, 2);
    if (type) {
      v.type = *type;
      v.variability = variability_of(r, sv, v.type);
      typed_attributes(r, typed, types, v);
    } else {
      leave_out(r, sv, "String", v);
    }
    derivative_of.push_back(typed.attribute("derivative").as_int(0));
    nodes.push_back(sv);
    md.variables.push_back(std::move(v));
  }
  const auto count = static_cast<int>(md.variables.size());
  const auto index = [&](const pugi::xml_node& u) {
    const int i = u.attribute("index").as_int(0);
    if (i < 1 || i > count) {
      r.fail(u, fmt::format("ModelStructure names variable index {} ('{}'), but only {} variables are declared", i,
                            u.attribute("index").value(), count));
    }
    return static_cast<std::size_t>(i - 1);
  };
  const auto structure = root.child("ModelStructure");
  for (const auto& u : structure.child("Outputs").children("Unknown")) (void)index(u);
  for (const auto& u : structure.child("Derivatives").children("Unknown")) {
    const std::size_t d = index(u);
    const int s = derivative_of[d];
    if (s < 1 || s > count) {
      r.fail(nodes[d], fmt::format("derivative '{}' names state index {}, which is not declared", md.variables[d].name, s));
    }
    md.states.push_back(static_cast<std::size_t>(s - 1));
  }
}

// ---- FMI 3.0 ---------------------------------------------------------------

void refuse_fmi3_features(const Reader& r, const pugi::xml_node& n) {
  const std::string element = n.name();
  const std::string name = n.attribute("name").value();
  if (element == "Clock") r.fail(n, fmt::format("'{}' is a Clock: FMI 3 clocks are not supported", name));
  if (n.child("Dimension")) r.fail(n, fmt::format("'{}' is an array: FMI 3 arrays are not supported", name));
  if (n.attribute("clocks")) r.fail(n, fmt::format("'{}' is clocked: FMI 3 clocks are not supported", name));
}

std::optional<ValueType> fmi3_type(const std::string& element) {
  for (int i = 0; i < value_type_count; ++i) {
    if (element == fmi3_name(static_cast<ValueType>(i))) return static_cast<ValueType>(i);
  }
  return std::nullopt;
}

void read_fmi3(const Reader& r, const pugi::xml_node& root, ModelDescription& md) {
  md.token = root.attribute("instantiationToken").value();
  if (!md.model_exchange.offered && !md.co_simulation.offered && root.child("ScheduledExecution")) {
    r.fail(root, "the FMU offers Scheduled Execution only: Cadmus runs Model Exchange and Co-Simulation");
  }
  std::map<std::string, DeclaredType> types;
  for (const auto& t : root.child("TypeDefinitions").children()) types[t.attribute("name").value()] = declared(r, t);
  std::map<std::uint32_t, std::size_t> by_reference;
  std::vector<std::optional<std::uint32_t>> derivative_of;
  std::vector<pugi::xml_node> nodes;
  for (const auto& n : root.child("ModelVariables").children()) {
    refuse_fmi3_features(r, n);
    const std::string element = n.name();
    ModelVariable v;
    v.name = n.attribute("name").value();
    v.description = n.attribute("description").value();
    v.value_reference = r.reference(n, "valueReference");
    v.causality = causality_of(r, n, 3);
    if (element == "String" || element == "Binary") {
      leave_out(r, n, element == "String" ? "String" : "Binary", v);
    } else {
      if (element == "Enumeration") v.type = ValueType::int64;
      else if (const auto t = fmi3_type(element)) v.type = *t;
      else r.fail(n, fmt::format("unknown variable element <{}>", element));
      v.variability = variability_of(r, n, v.type);
      typed_attributes(r, n, types, v);
    }
    if (!by_reference.emplace(v.value_reference, md.variables.size()).second) {
      r.fail(n, fmt::format("'{}' has valueReference {}, which '{}' has already", v.name, v.value_reference,
                            md.variables[by_reference[v.value_reference]].name));
    }
    derivative_of.push_back(n.attribute("derivative") ? std::optional(r.reference(n, "derivative")) : std::nullopt);
    nodes.push_back(n);
    md.variables.push_back(std::move(v));
  }
  const auto find = [&](const pugi::xml_node& at, std::uint32_t vr, const char* what) {
    const auto it = by_reference.find(vr);
    if (it == by_reference.end()) r.fail(at, fmt::format("{} names valueReference {}, which is not declared", what, vr));
    return it->second;
  };
  const auto structure = root.child("ModelStructure");
  for (const auto& u : structure.children()) {
    const std::string element = u.name();
    const std::size_t i = find(u, r.reference(u, "valueReference"), ("ModelStructure " + element).c_str());
    if (element == "EventIndicator") ++md.event_indicators;
    if (element != "ContinuousStateDerivative") continue;
    if (!derivative_of[i]) r.fail(nodes[i], fmt::format("'{}' is listed as a state derivative but names no state", md.variables[i].name));
    md.states.push_back(find(nodes[i], *derivative_of[i], ("the derivative attribute of '" + md.variables[i].name + "'").c_str()));
  }
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

ModelDescription read_model_description(const std::filesystem::path& xml, const std::string& fmu_name) {
  const std::string where = fmu_name + ": modelDescription.xml";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(xml, ec)) {
    throw Error(ErrorCode::parse, fmu_name + ": not an FMU: the archive has no modelDescription.xml at its root");
  }
  Reader r(read_text(xml), where);
  pugi::xml_document doc;
  const auto parsed = doc.load_buffer(r.text_.data(), r.text_.size());
  if (!parsed) {
    const auto line = 1 + std::count(r.text_.begin(), r.text_.begin() + std::min<std::ptrdiff_t>(parsed.offset, static_cast<std::ptrdiff_t>(r.text_.size())), '\n');
    throw Error(ErrorCode::parse, fmt::format("{}:{}: not valid XML: {}", where, line, parsed.description()));
  }
  const auto root = doc.child("fmiModelDescription");
  if (!root) r.fail("the root element is not <fmiModelDescription>", ErrorCode::parse);
  ModelDescription md;
  md.file = xml;
  md.version_text = root.attribute("fmiVersion").value();
  if (md.version_text.rfind("2.", 0) == 0) md.fmi_version = 2;
  else if (md.version_text.rfind("3.", 0) == 0) md.fmi_version = 3;
  else r.fail(root, "unknown fmiVersion '" + md.version_text + "': Cadmus reads FMI 2.0 and 3.0");
  md.model_name = root.attribute("modelName").value();
  md.description = root.attribute("description").value();
  read_interfaces(root, md);
  if (const auto de = root.child("DefaultExperiment")) {
    md.default_start_s = r.optional_number(de, "startTime").value_or(0.0);
    if (!std::isfinite(md.default_start_s)) r.fail(de, "DefaultExperiment startTime is not a finite number");
  }
  if (md.fmi_version == 2) read_fmi2(r, root, md);
  else read_fmi3(r, root, md);
  for (const auto s : md.states) md.variables[s].is_state = true;
  if (!md.model_exchange.offered && !md.co_simulation.offered) {
    r.fail(root, "the FMU offers neither Model Exchange nor Co-Simulation");
  }
  return md;
}

}  // namespace cadmus::fmi
