// Loading a compiled plant through dlopen, and the handles that read and
// write its storage directly.
#include "cadmus/plant/plant.hpp"

#include <dlfcn.h>

#include <utility>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "cadmus/error.hpp"

namespace cadmus::plant {

std::pair<double, double> storage_range(Type type) noexcept {
  switch (type) {
    case Type::f32:
      return {-std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
    case Type::f64:
      return {-std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    case Type::i8:
      return {-128.0, 127.0};
    case Type::i16:
      return {-32768.0, 32767.0};
    case Type::i32:
      return {-2147483648.0, 2147483647.0};
    case Type::i64:
      return {-9.2233720368547748e18, 9.2233720368547748e18};
    case Type::u8:
      return {0.0, 255.0};
    case Type::u16:
      return {0.0, 65535.0};
    case Type::u32:
      return {0.0, 4294967295.0};
    case Type::u64:
      return {0.0, 1.8446744073709550e19};
  }
  return {0.0, 0.0};
}

std::string range_problem(const VariableInfo& info, double value) {
  // A whole-number type first: 0.5 for an int32 is wrong for that reason, whatever its range.
  const bool whole = info.type != Type::f32 && info.type != Type::f64;
  if (whole && std::isfinite(value) && value != std::trunc(value)) {
    char text[160];
    std::snprintf(text, sizeof text, "%g is not a whole number ('%s' is %s)", value, info.name.c_str(),
                  std::string(to_string(info.type)).c_str());
    return text;
  }
  const auto [lo, hi] = storage_range(info.type);
  const double min = std::max(lo, info.min), max = std::min(hi, info.max);
  if (value >= min && value <= max) return {};
  char text[160];
  std::snprintf(text, sizeof text, "%g is outside the range [%g, %g]", value, min, max);
  return std::string(text) + (info.unit.empty() ? "" : " " + info.unit);
}

std::string_view to_string(Kind kind) noexcept {
  switch (kind) {
    case Kind::state: return "state";
    case Kind::input: return "input";
    case Kind::disturbance: return "disturbance";
    case Kind::parameter: return "parameter";
    case Kind::constant: return "constant";
    case Kind::variable: return "variable";
    case Kind::output: return "output";
  }
  return "?";
}

std::string_view to_string(Type type) noexcept {
  constexpr std::string_view names[] = {"float", "double", "int8",  "int16",  "int32",
                                        "int64", "uint8",  "uint16", "uint32", "uint64"};
  return names[static_cast<int>(type)];
}

double Handle::get() const noexcept {
  switch (type_) {
    case Type::f32: return *static_cast<const float*>(address_);
    case Type::f64: return *static_cast<const double*>(address_);
    case Type::i8: return *static_cast<const std::int8_t*>(address_);
    case Type::i16: return *static_cast<const std::int16_t*>(address_);
    case Type::i32: return *static_cast<const std::int32_t*>(address_);
    case Type::i64: return static_cast<double>(*static_cast<const std::int64_t*>(address_));
    case Type::u8: return *static_cast<const std::uint8_t*>(address_);
    case Type::u16: return *static_cast<const std::uint16_t*>(address_);
    case Type::u32: return *static_cast<const std::uint32_t*>(address_);
    case Type::u64: return static_cast<double>(*static_cast<const std::uint64_t*>(address_));
  }
  return 0.0;
}

namespace {

// double -> integer without undefined behaviour: rounded toward zero as a
// cast does, saturated at the type's ends, NaN as 0.
template <class T>
T saturate(double v) noexcept {
  if (std::isnan(v)) return T(0);
  constexpr double lo = static_cast<double>(std::numeric_limits<T>::min());
  // 2^digits, the first value past max(): exact in double for every type
  // (max() of a 64-bit type rounds to it, and adding 1 leaves it there).
  constexpr double hi = static_cast<double>(std::numeric_limits<T>::max()) + 1.0;
  if (v <= lo) return std::numeric_limits<T>::min();
  if (v >= hi) return std::numeric_limits<T>::max();
  return static_cast<T>(v);
}

template <class T>
void store(void* address, T value) noexcept {
  *static_cast<T*>(address) = value;
}

}  // namespace

void Handle::set(double v) {
  if (kind_ == Kind::constant) refuse_constant();
  write(v);
  if (kind_ == Kind::state) {
    Plant::check(abi_, abi_->states_edited(instance_), "after a state was edited");
  }
}

void Handle::refuse_constant() const {
  throw Error(ErrorCode::validation,
              "'" + std::string(abi_->variables[variable_].name) + "' is a constant of plant '" +
                  abi_->name + "': it is compiled in and cannot be set; declare it as a parameter "
                               "to change it between runs");
}

void Handle::write(double v) noexcept {
  switch (type_) {
    case Type::f32: store(address_, static_cast<float>(v)); return;
    case Type::f64: store(address_, v); return;
    case Type::i8: store(address_, saturate<std::int8_t>(v)); return;
    case Type::i16: store(address_, saturate<std::int16_t>(v)); return;
    case Type::i32: store(address_, saturate<std::int32_t>(v)); return;
    case Type::i64: store(address_, saturate<std::int64_t>(v)); return;
    case Type::u8: store(address_, saturate<std::uint8_t>(v)); return;
    case Type::u16: store(address_, saturate<std::uint16_t>(v)); return;
    case Type::u32: store(address_, saturate<std::uint32_t>(v)); return;
    case Type::u64: store(address_, saturate<std::uint64_t>(v)); return;
  }
}

struct Plant::Library {
  void* handle = nullptr;
  std::shared_ptr<void> owner;  // an adopted plant's table and what it needs
  ~Library() {
    if (handle) dlclose(handle);
  }
};

Plant Plant::adopt(const cadmus_plant_abi* abi, void* instance, std::shared_ptr<void> owner) {
  auto library = std::make_unique<Library>();
  library->owner = std::move(owner);
  return Plant(std::move(library), abi, instance);
}

Plant Plant::load(const std::filesystem::path& shared_object) {
  auto library = std::make_unique<Library>();
  library->handle = dlopen(shared_object.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library->handle) {
    throw Error(ErrorCode::load,
                "cannot load plant " + shared_object.string() + ": " + dlerror());
  }
  auto entry = reinterpret_cast<cadmus_plant_entry_fn>(dlsym(library->handle, CADMUS_PLANT_ENTRY));
  if (!entry) {
    throw Error(ErrorCode::load,
                shared_object.string() + " is not a Cadmus plant (no " CADMUS_PLANT_ENTRY ")");
  }
  const cadmus_plant_abi* abi = entry();
  if (!abi) throw Error(ErrorCode::load, shared_object.string() + " is not a Cadmus plant");
  if (abi->abi_version != CADMUS_PLANT_ABI_VERSION) {
    // abi_version and name keep their place in every version: the name can be read.
    throw Error(ErrorCode::abi_mismatch,
                "plant '" + std::string(abi->name ? abi->name : "?") + "' (" +
                    shared_object.string() + ") was built for plant interface version " +
                    std::to_string(abi->abi_version) + "; this cadmus loads version " +
                    std::to_string(CADMUS_PLANT_ABI_VERSION) +
                    ": rebuild it from its plant.yaml with this cadmus (cadmus build)");
  }
  void* instance = nullptr;
  check(abi, abi->create(&instance), "");
  return Plant(std::move(library), abi, instance);
}

// The message is copied into an Error made here: it lives in the plant's
// shared object, which may be unloaded before a caller up the stack reads it.
void Plant::check(const cadmus_plant_abi* abi, std::int32_t status, std::string_view context) {
  if (status == CADMUS_PLANT_OK) return;
  const char* message = abi->last_error();
  std::string text = "plant '" + std::string(abi->name) + "': " +
                     (message && *message ? message : "its code failed without a message");
  if (!context.empty()) text += " (" + std::string(context) + ")";
  throw Error(ErrorCode::model_refused, text);
}

Plant::Plant(std::unique_ptr<Library> library, const cadmus_plant_abi* abi, void* instance)
    : library_(std::move(library)), abi_(abi), instance_(instance) {
  for (std::uint32_t i = 0; i < abi->variable_count; ++i) {
    const auto& v = abi->variables[i];
    variables_.push_back({v.name, v.unit, static_cast<Kind>(v.kind), static_cast<Type>(v.type),
                          v.length, v.min, v.max});
    if (variables_.back().kind == Kind::state) state_variables_.push_back(i);
  }
}

Plant::Plant(Plant&& other) noexcept { *this = std::move(other); }

Plant& Plant::operator=(Plant&& other) noexcept {
  if (this != &other) {
    if (abi_ && instance_) abi_->destroy(instance_);
    library_ = std::move(other.library_);
    abi_ = std::exchange(other.abi_, nullptr);
    instance_ = std::exchange(other.instance_, nullptr);
    variables_ = std::move(other.variables_);
    state_variables_ = std::move(other.state_variables_);
  }
  return *this;
}

Plant::~Plant() {
  if (abi_ && instance_) abi_->destroy(instance_);
}

std::string_view Plant::name() const noexcept { return abi_->name; }
std::string_view Plant::description() const noexcept { return abi_->description; }
std::string_view Plant::solver() const noexcept { return abi_->solver; }
double Plant::sample_time_s() const noexcept { return abi_->sample_time_s; }
int Plant::substeps() const noexcept { return static_cast<int>(abi_->substeps); }
const std::vector<VariableInfo>& Plant::variables() const noexcept { return variables_; }

std::size_t Plant::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    if (variables_[i].name == name) return i;
  }
  throw Error(ErrorCode::validation,
              "plant '" + std::string(abi_->name) + "' has no variable '" + std::string(name) + "'");
}

Handle Plant::handle(std::string_view name, std::size_t element) const {
  return handle(index_of(name), element);
}

Handle Plant::handle(std::size_t variable, std::size_t element) const {
  const auto& info = variables_.at(variable);
  if (element >= info.length) {
    throw Error(ErrorCode::validation, "'" + info.name + "' has " +
                                                 std::to_string(info.length) +
                                                 " elements; element " + std::to_string(element) +
                                                 " does not exist");
  }
  auto* base = static_cast<unsigned char*>(abi_->address(instance_, static_cast<std::uint32_t>(variable)));
  constexpr std::size_t sizes[] = {4, 8, 1, 2, 4, 8, 1, 2, 4, 8};
  return Handle(base + element * sizes[static_cast<int>(info.type)], info.type, info.kind, abi_,
                instance_, static_cast<std::uint32_t>(variable));
}

std::int32_t Plant::step() {
  std::int32_t state = -1;
  const std::int32_t status = abi_->step(instance_, &state);
  if (status == CADMUS_PLANT_NON_FINITE) return state;
  if (status != CADMUS_PLANT_OK) {
    char where[96];
    std::snprintf(where, sizeof where, "in step %lld, from t = %.9g s",
                  static_cast<long long>(step_index()), time_s());
    check(abi_, status, where);
  }
  return -1;
}

void Plant::step_checked() {
  const std::int32_t bad = step();
  if (bad >= 0) throw Error(ErrorCode::non_finite_state, non_finite_report(bad));
}

std::string Plant::non_finite_report(std::int32_t state) const {
  const auto& info = variables_[state_variables_[static_cast<std::size_t>(state)]];
  const double value = handle(state_variables_[static_cast<std::size_t>(state)]).get();
  char head[256];
  std::snprintf(head, sizeof head, "state '%s' became %g at t = %.9g s (step %lld); ",
                info.name.c_str(), value, time_s(), static_cast<long long>(step_index()));
  std::string report = head;
  report += "last finite values:";
  const double* previous = abi_->previous_states(instance_);
  for (std::size_t i = 0; i < state_variables_.size(); ++i) {
    char item[160];
    std::snprintf(item, sizeof item, "%s %s = %.17g", i ? "," : "",
                  variables_[state_variables_[i]].name.c_str(), previous[i]);
    report += item;
  }
  return report;
}

std::vector<ElementRef> recordable_elements(const Plant& plant) {
  std::vector<ElementRef> out;
  for (std::size_t i = 0; i < plant.variables().size(); ++i) {
    const auto& v = plant.variables()[i];
    if (v.kind == Kind::constant) continue;
    for (std::size_t e = 0; e < v.length; ++e) {
      out.push_back({v.length == 1 ? v.name : v.name + "[" + std::to_string(e) + "]", i, e});
    }
  }
  return out;
}

void Plant::refresh_outputs() { check(abi_, abi_->refresh_outputs(instance_), "computing the outputs"); }

void Plant::states_edited() {
  check(abi_, abi_->states_edited(instance_), "after a state was edited");
}

void Plant::reset() { check(abi_, abi_->reset(instance_), ""); }

std::int64_t Plant::step_index() const noexcept { return abi_->step_index(instance_); }
double Plant::time_s() const noexcept {
  return static_cast<double>(step_index()) * abi_->sample_time_s;
}

}  // namespace cadmus::plant
