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
};

// Cadmus kind -> FMI causality and variability. The plant steps at the ends
// of its periods, so everything but the inputs and parameters is discrete.
std::vector<Entry> entries(const plant::Plant& p, const std::map<std::string, std::string>& text) {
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
      case plant::Kind::output: causality = "output"; break;
      default: break;
    }
    const auto it = text.find(v.name);
    for (std::size_t e = 0; e < v.length; ++e) {
      const std::string name = v.length == 1 ? v.name : v.name + "[" + std::to_string(e) + "]";
      ranged = ranged && std::isfinite(v.min) && std::isfinite(v.max);
      out.push_back({name, v.unit, it == text.end() ? "" : it->second, causality, variability,
                     p.handle(i, e).get(), v.min, v.max, ranged});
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

std::string model_description(const plant::Plant& p, const plantdef::PlantSpec& spec, const std::string& token,
                              int version) {
  const auto list = entries(p, descriptions(spec));
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += fmt::format("<fmiModelDescription fmiVersion=\"{}\" modelName=\"{}\" description=\"{}\" {}=\"{}\" "
                     "generationTool=\"Cadmus\" variableNamingConvention=\"flat\"{}>\n",
                     version == 2 ? "2.0" : "3.0", escaped(spec.name), escaped(spec.description),
                     version == 2 ? "guid" : "instantiationToken", token,
                     version == 2 ? " numberOfEventIndicators=\"0\"" : "");
  xml += fmt::format("  <ModelExchange modelIdentifier=\"{}\"/>\n", spec.name);
  xml += fmt::format("  <CoSimulation modelIdentifier=\"{}\"{}/>\n", spec.name,
                     version == 3 ? fmt::format(" fixedInternalStepSize=\"{:.17g}\"", p.sample_time_s()) : "");
  std::set<std::string> units;
  for (const auto& e : list) {
    if (!e.unit.empty()) units.insert(e.unit);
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
  xml += "  </ModelVariables>\n  <ModelStructure>\n";
  if (version == 2) xml += "    <Outputs>\n";
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].causality != "output") continue;
    // FMI 2 names a variable by its index (from 1, time first); FMI 3 by its reference.
    xml += version == 2 ? fmt::format("      <Unknown index=\"{}\"/>\n", i + 2)
                        : fmt::format("    <Output valueReference=\"{}\"/>\n", i + 1);
  }
  if (version == 2) xml += "    </Outputs>\n";
  xml += "  </ModelStructure>\n</fmiModelDescription>\n";
  return xml;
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

void export_fmu(const fs::path& plant_file, const fs::path& out, int version) {
  if (version != 2 && version != 3) {
    throw Error(ErrorCode::invalid_argument, fmt::format("--fmi {}: Cadmus exports FMI 2 or 3", version));
  }
  plantdef::Diagnostics d(plant_file.string());
  plantdef::PlantSpec spec;
  if (!plantdef::check_plant(plant_file, d, spec)) throw Error(ErrorCode::validation, d.data());
  const auto options = plantdef::default_build_options();
  const auto built = plantdef::build_plant(spec, options);
  const auto plant = plant::Plant::load(built.shared_object);
  const std::string token = "{cadmus-plant-" + spec.name + "-" + built.shared_object.parent_path().filename().string() + "}";
  const fs::path wrapper = fs::path(CADMUS_FMU_WRAPPER_DIR) / fmt::format("cadmus_fmu_wrapper_fmi{}.so", version);
  const std::string platform = version == 2 ? "linux64" : "x86_64-linux";
  Archive a(out);
  a.text("modelDescription.xml", model_description(plant, spec, token, version));
  a.file("binaries/" + platform + "/" + spec.name + ".so", wrapper);
  a.file("resources/plant.so", built.shared_object);
  a.file("resources/libcadmus_core.so", options.library_dir / "libcadmus_core.so");
  a.close();
}

}  // namespace cadmus::fmi
