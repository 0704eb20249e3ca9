// export_fmu: a plant file as an FMU (export_fmu.hpp). The FMU's binary is
// the plain-C wrapper of src/fmu_wrapper (built with Cadmus), which loads the
// compiled plant from resources/; this file writes the model description and
// packs the archive with libzip.
#include "cadmus/fmi/export_fmu.hpp"

#include <zip.h>

#include <cmath>
#include <list>
#include <map>
#include <set>

#include <fmt/core.h>

#include "cadmus/error.hpp"
#include "cadmus/plant/plant.hpp"
#include "continuous_form.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"

namespace cadmus::fmi {
namespace fs = std::filesystem;
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::map<std::string, std::string> descriptions(const plantdef::PlantSpec& spec) {
  std::map<std::string, std::string> out;
  for (const auto* list : {&spec.states, &spec.inputs, &spec.disturbances, &spec.constants, &spec.parameters,
                           &spec.variables}) {
    for (const auto& d : *list) out[d.name] = d.description;
  }
  for (const auto& o : spec.outputs) out[o.declaration.name] = o.declaration.description;
  return out;
}

struct Entry {
  std::string name, unit, description, causality, variability;
  double start, min, max;
  bool ranged;
  bool state;
};

// Cadmus kind -> FMI causality and variability. With Model Exchange (`me`)
// the states and outputs are continuous (a host integrates them); the
// variables change only in pre_solve and post_solve, at the sampling
// instants, so they are discrete. Without it (Co-Simulation only) the plant
// steps at the ends of its periods and everything it computes is discrete.
std::vector<Entry> entries(const plant::Plant& p, const std::map<std::string, std::string>& text, bool me) {
  std::vector<Entry> out;
  for (std::size_t i = 0; i < p.variables().size(); ++i) {
    const auto& v = p.variables()[i];
    std::string causality = "local", variability = "discrete";
    bool ranged = false;
    switch (v.kind) {
      case plant::Kind::input:
      case plant::Kind::disturbance: causality = "input", variability = "continuous", ranged = true; break;
      case plant::Kind::parameter: causality = "parameter", variability = "tunable", ranged = true; break;
      case plant::Kind::constant: variability = "constant"; break;
      case plant::Kind::output: causality = "output", variability = me ? "continuous" : "discrete"; break;
      case plant::Kind::state: variability = me ? "continuous" : "discrete"; break;
      default: break;
    }
    const auto it = text.find(v.name);
    for (std::size_t e = 0; e < v.length; ++e) {
      const std::string name = v.length == 1 ? v.name : v.name + "[" + std::to_string(e) + "]";
      ranged = ranged && std::isfinite(v.min) && std::isfinite(v.max);
      out.push_back({name, v.unit, it == text.end() ? "" : it->second, causality, variability,
                     p.handle(i, e).get(), v.min, v.max, ranged, v.kind == plant::Kind::state});
    }
  }
  return out;
}

std::string variable_xml(const Entry& e, std::size_t vr, int version) {
  std::string attributes = fmt::format("name=\"{}\" valueReference=\"{}\" causality=\"{}\" variability=\"{}\"",
                                       escaped(e.name), vr, e.causality, e.variability);
  if (!e.description.empty()) attributes += " description=\"" + escaped(e.description) + "\"";
  if (e.causality != "input") attributes += " initial=\"exact\"";
  std::string typed;
  if (!e.unit.empty()) typed += " unit=\"" + escaped(e.unit) + "\"";
  if (e.ranged) typed += fmt::format(" min=\"{:.17g}\" max=\"{:.17g}\"", e.min, e.max);
  typed += fmt::format(" start=\"{:.17g}\"", e.start);
  if (version == 2) return fmt::format("    <ScalarVariable {}>\n      <Real{}/>\n    </ScalarVariable>\n", attributes, typed);
  return fmt::format("    <Float64 {}{}/>\n", attributes, typed);
}

// der(x) of state `s` (its entry), calculated from the equations: FMI 2 names
// the state by its index among the variables (from 1, time first), FMI 3 by
// its value reference.
std::string derivative_xml(const Entry& s, std::size_t state_index, std::size_t vr, int version) {
  const std::string unit = s.unit.empty() ? "" : " unit=\"" + escaped(s.unit) + "/s\"";
  const std::string attributes = fmt::format(
      "name=\"der({})\" valueReference=\"{}\" causality=\"local\" variability=\"continuous\" initial=\"calculated\"",
      escaped(s.name), vr);
  if (version == 2) {
    return fmt::format("    <ScalarVariable {}>\n      <Real derivative=\"{}\"{}/>\n    </ScalarVariable>\n",
                       attributes, state_index + 2, unit);
  }
  return fmt::format("    <Float64 {} derivative=\"{}\"{}/>\n", attributes, state_index + 1, unit);
}

std::string model_structure(const std::vector<Entry>& list, std::size_t states, int version) {
  std::string xml = "  <ModelStructure>\n";
  const std::size_t first_derivative = list.size() + 1;  // value reference; FMI 2 index is one more
  if (version == 2) {
    auto unknowns = [&](const char* element, const std::vector<std::size_t>& refs) {
      if (refs.empty()) return;
      xml += fmt::format("    <{}>\n", element);
      for (const auto r : refs) xml += fmt::format("      <Unknown index=\"{}\"/>\n", r + 1);
      xml += fmt::format("    </{}>\n", element);
    };
    std::vector<std::size_t> outputs, derivatives;
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (list[i].causality == "output") outputs.push_back(i + 1);
    }
    for (std::size_t k = 0; k < states; ++k) derivatives.push_back(first_derivative + k);
    unknowns("Outputs", outputs);
    unknowns("Derivatives", derivatives);
    unknowns("InitialUnknowns", derivatives);  // the only variables with initial="calculated"
  } else {
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (list[i].causality == "output") xml += fmt::format("    <Output valueReference=\"{}\"/>\n", i + 1);
    }
    for (std::size_t k = 0; k < states; ++k) {
      xml += fmt::format("    <ContinuousStateDerivative valueReference=\"{}\"/>\n", first_derivative + k);
    }
    for (std::size_t k = 0; k < states; ++k) {
      xml += fmt::format("    <InitialUnknown valueReference=\"{}\"/>\n", first_derivative + k);
    }
  }
  return xml + "  </ModelStructure>\n";
}

std::string model_description(const plant::Plant& p, const plantdef::PlantSpec& spec, const std::string& token,
                              int version, bool me) {
  const auto list = entries(p, descriptions(spec), me);
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += fmt::format("<fmiModelDescription fmiVersion=\"{}\" modelName=\"{}\" description=\"{}\" {}=\"{}\" "
                     "generationTool=\"Cadmus\" variableNamingConvention=\"flat\"{}>\n",
                     version == 2 ? "2.0" : "3.0", escaped(spec.name), escaped(spec.description),
                     version == 2 ? "guid" : "instantiationToken", token,
                     version == 2 ? " numberOfEventIndicators=\"0\"" : "");
  const bool sampled = spec.pre_solve.present || spec.post_solve.present;
  if (me) {
    // Said in the file itself, for whoever reads it: what a host integrates.
    xml += fmt::format("  <!-- Model Exchange: the {} states are continuous states, their derivatives the plant's own "
                       "equations.{} -->\n",
                       spec.states.size(),
                       sampled ? fmt::format(" pre_solve and post_solve run only at the sampling instants, time "
                                             "events every {:.17g} s; the variables they set are held between them.",
                                             p.sample_time_s())
                               : "");
    // Its completedIntegratorStep does nothing (FMI 3's default says so already).
    xml += fmt::format("  <ModelExchange modelIdentifier=\"{}\"{}/>\n", spec.name,
                       version == 2 ? " completedIntegratorStepNotNeeded=\"true\"" : "");
  }
  xml += fmt::format("  <CoSimulation modelIdentifier=\"{}\"{}/>\n", spec.name,
                     version == 3 ? fmt::format(" fixedInternalStepSize=\"{:.17g}\"", p.sample_time_s()) : "");
  std::set<std::string> units;
  for (const auto& e : list) {
    if (e.unit.empty()) continue;
    units.insert(e.unit);
    if (me && e.state) units.insert(e.unit + "/s");
  }
  if (!units.empty()) {
    xml += "  <UnitDefinitions>\n";
    for (const auto& u : units) xml += "    <Unit name=\"" + escaped(u) + "\"/>\n";
    xml += "  </UnitDefinitions>\n";
  }
  xml += fmt::format("  <DefaultExperiment startTime=\"0\" stepSize=\"{:.17g}\"/>\n", p.sample_time_s());
  xml += "  <ModelVariables>\n";
  xml += version == 2 ? "    <ScalarVariable name=\"time\" valueReference=\"0\" causality=\"independent\" "
                        "variability=\"continuous\">\n      <Real/>\n    </ScalarVariable>\n"
                      : "    <Float64 name=\"time\" valueReference=\"0\" causality=\"independent\" "
                        "variability=\"continuous\"/>\n";
  for (std::size_t i = 0; i < list.size(); ++i) xml += variable_xml(list[i], i + 1, version);
  const std::size_t states = me ? spec.states.size() : 0;
  for (std::size_t k = 0; k < states; ++k) xml += derivative_xml(list[k], k, list.size() + 1 + k, version);
  xml += "  </ModelVariables>\n";
  xml += model_structure(list, states, version);
  return xml + "</fmiModelDescription>\n";
}

class Archive {
 public:
  explicit Archive(const fs::path& out) : out_(out) {
    int code = 0;
    z_ = zip_open(out.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
    if (!z_) throw Error(ErrorCode::io, "cannot write " + out.string());
  }
  ~Archive() {
    if (z_) zip_discard(z_);
  }
  void file(const std::string& entry, const fs::path& source) {
    zip_source_t* s = zip_source_file(z_, source.c_str(), 0, -1);
    add(entry, s, source.string());
  }
  void text(const std::string& entry, std::string content) {
    texts_.push_back(std::move(content));
    zip_source_t* s = zip_source_buffer(z_, texts_.back().data(), texts_.back().size(), 0);
    add(entry, s, entry);
  }
  void close() {
    if (zip_close(z_) != 0) throw Error(ErrorCode::io, "cannot write " + out_.string() + ": " + zip_strerror(z_));
    z_ = nullptr;
  }

 private:
  void add(const std::string& entry, zip_source_t* s, const std::string& what) {
    if (!s || zip_file_add(z_, entry.c_str(), s, ZIP_FL_OVERWRITE) < 0) {
      if (s) zip_source_free(s);
      throw Error(ErrorCode::io, "cannot add " + what + " to " + out_.string() + ": " + zip_strerror(z_));
    }
  }
  fs::path out_;
  zip_t* z_ = nullptr;
  std::list<std::string> texts_;  // buffers live until zip_close
};

}  // namespace

std::string export_fmu(const fs::path& plant_file, const fs::path& out, int version) {
  if (version != 2 && version != 3) {
    throw Error(ErrorCode::invalid_argument, fmt::format("--fmi {}: Cadmus exports FMI 2 or 3", version));
  }
  plantdef::Diagnostics d(plant_file.string());
  plantdef::PlantSpec spec;
  if (!plantdef::check_plant(plant_file, d, spec)) throw Error(ErrorCode::validation, d.data());
  auto options = plantdef::default_build_options();
  // The FMU carries the model library inside its plant: a host that is Cadmus (of
  // another version, perhaps) has its own libcadmus_core.so loaded already.
  options.self_contained = true;
  const auto built = plantdef::build_plant(spec, options);
  const auto plant = plant::Plant::load(built.shared_object);
  const std::string token = "{cadmus-plant-" + spec.name + "-" + built.shared_object.parent_path().filename().string() + "}";
  const fs::path wrapper = fs::path(CADMUS_FMU_WRAPPER_DIR) / fmt::format("cadmus_fmu_wrapper_fmi{}.so", version);
  const std::string platform = version == 2 ? "linux64" : "x86_64-linux";
  const std::string obstacle = continuous_form_obstacle(spec);
  Archive a(out);
  a.text("modelDescription.xml", model_description(plant, spec, token, version, obstacle.empty()));
  a.file("binaries/" + platform + "/" + spec.name + ".so", wrapper);
  a.file("resources/plant.so", built.shared_object);
  a.close();
  if (obstacle.empty()) return "";
  return fmt::format("{}: the FMU offers Co-Simulation only, no Model Exchange: {}", plant_file.string(), obstacle);
}

}  // namespace cadmus::fmi
