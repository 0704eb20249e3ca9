// A loaded plant: the interface the rest of Cadmus (executive, links,
// recorder) uses, whatever plant.yaml it came from. Names are resolved to
// handles once, before a run; a handle reads and writes the plant's storage
// directly, so nothing is looked up by name per step.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cadmus/plant/plant_abi.h"

namespace cadmus::plant {

enum class Kind { state, input, disturbance, parameter, constant, variable, output };
enum class Type { f32, f64, i8, i16, i32, i64, u8, u16, u32, u64 };

std::string_view to_string(Kind kind) noexcept;
std::string_view to_string(Type type) noexcept;

struct VariableInfo {
  std::string name;
  std::string unit;
  Kind kind;
  Type type;
  std::size_t length;  // 1 for a scalar
  double min;          // an input's or parameter's allowed range; -inf/+inf otherwise
  double max;
};

// The values a variable of this storage type holds: converting anything else is undefined.
[[nodiscard]] std::pair<double, double> storage_range(Type type) noexcept;

// The one range rule for every way a value is given (--set, a scenario's
// overrides and events, the run API, the monitor): the declared range within
// what the storage type holds. "40 is outside the range [-35, 35] N m", or
// empty when the value is within it. Never clamped.
[[nodiscard]] std::string range_problem(const VariableInfo& info, double value);

// One element of one variable, read and written as a double.
class Handle {
 public:
  Handle() = default;
  [[nodiscard]] double get() const noexcept;
  // Converted to the variable's type; an integer type saturates at its ends
  // (NaN gives 0), so no value is undefined behaviour. Setting a state tells
  // the plant (Plant::states_edited). Throws cadmus::Error naming the variable
  // for a constant (compiled in, read-only), and with the plant's message
  // when its code fails while taking in an edited state.
  void set(double value);
  [[nodiscard]] bool valid() const noexcept { return address_ != nullptr; }
  // False for a constant: set() would refuse it.
  [[nodiscard]] bool writable() const noexcept { return valid() && kind_ != Kind::constant; }
  // True when both handles read and write the same element.
  [[nodiscard]] bool same_storage(const Handle& other) const noexcept {
    return address_ == other.address_;
  }

 private:
  friend class Plant;
  Handle(void* address, Type type, Kind kind, const cadmus_plant_abi* abi, void* instance,
         std::uint32_t variable)
      : address_(address), abi_(abi), instance_(instance), variable_(variable), type_(type),
        kind_(kind) {}
  void write(double value) noexcept;
  [[noreturn]] void refuse_constant() const;

  void* address_ = nullptr;
  const cadmus_plant_abi* abi_ = nullptr;  // for a state: the plant to tell of an edit
  void* instance_ = nullptr;
  std::uint32_t variable_ = 0;
  Type type_ = Type::f64;
  Kind kind_ = Kind::variable;
};

class Plant {
 public:
  // Loads a shared object built by `cadmus build`. Throws cadmus::Error
  // naming the file when it cannot be opened or is not a Cadmus plant.
  static Plant load(const std::filesystem::path& shared_object);
  // A plant whose table and instance were made in this program (an imported
  // FMU, src/fmi): `owner` keeps the table and whatever its functions use
  // alive until after destroy(instance). create() of such a table is not
  // called: the instance comes made.
  static Plant adopt(const cadmus_plant_abi* abi, void* instance, std::shared_ptr<void> owner);

  Plant(Plant&&) noexcept;
  Plant& operator=(Plant&&) noexcept;
  ~Plant();

  [[nodiscard]] std::string_view name() const noexcept;
  [[nodiscard]] std::string_view description() const noexcept;
  [[nodiscard]] std::string_view solver() const noexcept;
  [[nodiscard]] double sample_time_s() const noexcept;
  [[nodiscard]] int substeps() const noexcept;
  [[nodiscard]] const std::vector<VariableInfo>& variables() const noexcept;

  // Index into variables(), or throws cadmus::Error naming the unknown name.
  [[nodiscard]] std::size_t index_of(std::string_view name) const;
  // Throws cadmus::Error for an unknown name or an element beyond the length.
  [[nodiscard]] Handle handle(std::string_view name, std::size_t element = 0) const;
  [[nodiscard]] Handle handle(std::size_t variable, std::size_t element = 0) const;

  // One sampling period; returns -1 or the index of the first non-finite
  // state. Throws cadmus::Error with the plant's message when its code throws.
  std::int32_t step();
  // One sampling period; throws cadmus::Error naming the first state that is
  // not finite, the time, and the last finite values of all states, or with
  // the plant's message when its code throws.
  void step_checked();
  // Throws cadmus::Error when a model refuses the parameters (its constructor
  // throws); the plant is then left as it was.
  void reset();

  // Recomputes the outputs from the present values (after sets between steps).
  void refresh_outputs();
  // States were written from outside between steps: a multistep solver
  // starts its history again and the outputs are recomputed. Handle::set on a
  // state calls it; a program writing states through address() must too.
  void states_edited();

  [[nodiscard]] std::int64_t step_index() const noexcept;
  [[nodiscard]] double time_s() const noexcept;  // step_index x sample time

 private:
  struct Library;
  Plant(std::unique_ptr<Library> library, const cadmus_plant_abi* abi, void* instance);
  [[nodiscard]] std::string non_finite_report(std::int32_t state) const;
  friend class Handle;
  // Throws cadmus::Error with the plant's message unless status is CADMUS_PLANT_OK.
  static void check(const cadmus_plant_abi* abi, std::int32_t status, std::string_view context);

  std::unique_ptr<Library> library_;
  const cadmus_plant_abi* abi_ = nullptr;
  void* instance_ = nullptr;
  std::vector<VariableInfo> variables_;
  std::vector<std::size_t> state_variables_;  // indices of states in variables_
};

// One element of one variable, by name: "omega", or "taps[2]" for an array.
struct ElementRef {
  std::string name;
  std::size_t variable;  // index into Plant::variables()
  std::size_t element;
};

// Every variable but the constants, arrays element by element: what a
// recording holds when nobody chose its columns.
std::vector<ElementRef> recordable_elements(const Plant& plant);

}  // namespace cadmus::plant
