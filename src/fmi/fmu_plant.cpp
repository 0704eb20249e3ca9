// load_fmu: the archive unpacked, its model description read, its binary
// loaded, and a plant table (plant_abi.h) filled whose functions drive an
// FmuInstance. The table's functions catch everything: no exception crosses
// the plant interface, as for a compiled plant.
#include "cadmus/fmi/fmu_plant.hpp"

#include <dlfcn.h>

#include <cmath>
#include <cstdio>
#include <set>

#include <fmt/core.h>

#include "cadmus/error.hpp"
#include "fmu_instance.hpp"
#include "fmu_model.hpp"
#include "narrow_types.hpp"

namespace cadmus::fmi {
namespace fs = std::filesystem;

Library::~Library() {
  if (handle) dlclose(handle);
}

namespace {

thread_local std::string last_error_text;

const char* last_error() { return last_error_text.c_str(); }

template <class F>
std::int32_t guarded(F&& f) noexcept {
  try {
    f();
    return CADMUS_PLANT_OK;
  } catch (const std::exception& e) {
    last_error_text = e.what();
  } catch (...) {
    last_error_text = "an unknown exception";
  }
  return CADMUS_PLANT_FAILED;
}

FmuInstance& of(void* p) { return *static_cast<FmuInstance*>(p); }

std::int32_t refuse_create(void** plant) {
  *plant = nullptr;
  last_error_text = "an FMU plant's instance is made by load_fmu";
  return CADMUS_PLANT_FAILED;
}
void destroy(void* p) { delete static_cast<FmuInstance*>(p); }
std::int32_t reset(void* p) { return guarded([&] { of(p).reset(); }); }
std::int32_t step(void* p, std::int32_t* state) {
  const auto status = guarded([&] { of(p).step(); });
  if (status != CADMUS_PLANT_OK) return status;
  *state = of(p).non_finite_state();
  return *state >= 0 ? CADMUS_PLANT_NON_FINITE : CADMUS_PLANT_OK;
}
void* address(void* p, std::uint32_t variable) { return of(p).address(variable); }
const double* previous_states(const void* p) { return static_cast<const FmuInstance*>(p)->previous_states(); }
std::int64_t step_index(const void* p) { return static_cast<const FmuInstance*>(p)->step_index(); }
std::int32_t refresh_outputs(void* p) { return guarded([&] { of(p).refresh_outputs(); }); }
std::int32_t states_edited(void* p) { return guarded([&] { of(p).states_edited(); }); }

std::string platforms_in(const fs::path& root) {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root / "binaries", ec)) names.insert(e.path().filename().string());
  if (names.empty()) return "it has no binaries folder";
  std::string out = "it has binaries for";
  for (const auto& n : names) out += " " + n;
  return out;
}

InterfaceKind choose_interface(const FmuModel& m) {
  const auto& want = m.options.interface;
  const bool me = m.md.model_exchange.offered, cs = m.md.co_simulation.offered;
  if (want == "model_exchange" || (want.empty() && me)) {
    if (!me) throw Error(ErrorCode::validation, m.fmu_name + ": the FMU offers no Model Exchange interface");
    return InterfaceKind::model_exchange;
  }
  if (want == "co_simulation" || want.empty()) {
    if (!cs) throw Error(ErrorCode::validation, m.fmu_name + ": the FMU offers no Co-Simulation interface");
    return InterfaceKind::co_simulation;
  }
  throw Error(ErrorCode::invalid_argument,
              "fmu interface '" + want + "' must be model_exchange or co_simulation");
}

Method choose_method(const std::string& s) {
  if (s == "euler") return Method::euler;
  if (s == "heun") return Method::heun;
  if (s == "rk4") return Method::rk4;
  throw Error(ErrorCode::invalid_argument, "fmu solver '" + s + "' must be euler, heun or rk4 (abm4's history "
                                                              "does not survive an FMU's events)");
}

void open_binary(FmuModel& m) {
  const auto& id = m.kind == InterfaceKind::model_exchange ? m.md.model_exchange.model_identifier
                                                           : m.md.co_simulation.model_identifier;
  const char* platform = m.md.fmi_version == 2 ? "linux64" : "x86_64-linux";
  const fs::path relative = fs::path("binaries") / platform / (id + ".so");
  m.so = m.files.root() / relative;
  std::error_code ec;
  if (!fs::is_regular_file(m.so, ec)) {
    throw Error(ErrorCode::load, fmt::format("{}: no binary for this platform: {} is not in the archive ({})",
                                             m.fmu_name, relative.string(), platforms_in(m.files.root())));
  }
  m.library.handle = dlopen(m.so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!m.library.handle) {
    throw Error(ErrorCode::load, fmt::format("{}: cannot load {}: {}", m.fmu_name, relative.string(), dlerror()));
  }
}

void check_period(const FmuModel& m, double& step, int& substeps) {
  if (m.options.step_s) step = *m.options.step_s;
  else if (m.md.default_step_s) step = *m.md.default_step_s;
  else throw Error(ErrorCode::validation, m.fmu_name + ": the FMU gives no DefaultExperiment stepSize: give fmu: {step: S}");
  if (!(step > 0.0) || !std::isfinite(step)) {
    throw Error(ErrorCode::validation, fmt::format("{}: the sampling period {:g} s must be positive", m.fmu_name, step));
  }
  substeps = m.options.substeps;
  if (substeps < 1) throw Error(ErrorCode::validation, "fmu substeps must be a whole number of at least 1");
}

}  // namespace

void fill_plant_table(FmuModel& m) {
  for (const auto& v : m.map.variables) {
    const auto type = static_cast<std::int32_t>(plant_type(v.type));
    m.infos.push_back({v.name.c_str(), v.unit.c_str(), static_cast<std::int32_t>(v.kind), type, 1, v.min, v.max});
  }
  double period = 0.0;
  int substeps = 1;
  check_period(m, period, substeps);
  static const char* const methods[] = {"euler", "heun", "rk4"};
  m.solver_name = m.kind == InterfaceKind::co_simulation ? "fmu co-simulation" : methods[static_cast<int>(m.method)];
  auto& a = m.abi;
  a.abi_version = CADMUS_PLANT_ABI_VERSION;
  a.name = m.md.model_name.c_str();
  a.description = m.md.description.c_str();
  a.solver = m.solver_name.c_str();
  a.sample_time_s = period;
  a.substeps = static_cast<std::uint32_t>(substeps);
  a.variable_count = static_cast<std::uint32_t>(m.infos.size());
  a.variables = m.infos.data();
  a.last_error = last_error;
  a.create = refuse_create;
  a.destroy = destroy;
  a.reset = reset;
  a.step = step;
  a.address = address;
  a.previous_states = previous_states;
  a.step_index = step_index;
  a.refresh_outputs = refresh_outputs;
  a.states_edited = states_edited;
  a.state_count = 0;
  for (const auto& info : m.infos) a.state_count += info.kind == CADMUS_STATE;
  a.sampled = 0;
  a.derivatives = nullptr;  // an imported FMU is never exported again
  a.begin_period = nullptr;
  a.end_period = nullptr;
}

void* create_instance(FmuModel& m) {
  auto instance = std::make_unique<FmuInstance>(m);
  instance->initialise();
  return instance.release();
}

bool is_fmu_path(const fs::path& path) { return path.extension() == ".fmu"; }

plant::Plant load_fmu(const fs::path& fmu, const FmuOptions& options) {
  auto m = std::make_shared<FmuModel>();
  m->fmu_name = fmu.string();
  m->options = options;
  m->method = choose_method(options.solver);
  std::error_code ec;
  if (!fs::exists(fmu, ec)) throw Error(ErrorCode::file_not_found, fmu.string() + ": no such file");
  m->files = extract_fmu(fmu);
  m->md = read_model_description(m->files.root() / "modelDescription.xml", m->fmu_name);
  for (const auto& v : m->md.variables) {
    if (v.left_out.empty()) continue;
    std::fputs(fmt::format("{}: {} variable '{}' is left out of the plant's variables (Cadmus variables are numbers)\n",
                           m->fmu_name, v.left_out, v.name).c_str(), stderr);
  }
  m->kind = choose_interface(*m);
  m->map = map_variables(m->md, m->kind == InterfaceKind::model_exchange);
  fill_plant_table(*m);
  open_binary(*m);
  void* instance = create_instance(*m);
  return plant::Plant::adopt(&m->abi, instance, m);
}

}  // namespace cadmus::fmi
