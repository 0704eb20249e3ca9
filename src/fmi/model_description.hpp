// What Cadmus reads of an FMU's modelDescription.xml (FMI 2.0 chapter 2.2,
// FMI 3.0 section 2.4): the interfaces offered, the variables with their
// value references, causality, variability, type, unit, start and range, the
// continuous states and the number of event indicators. Whatever an FMU
// declares that Cadmus cannot run (FMI 3 clocks, arrays, strings, ...) is
// refused here with the feature named, never left out.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cadmus::fmi {

enum class Causality { parameter, calculated_parameter, input, output, local, independent };
enum class Variability { constant, fixed, tunable, discrete, continuous };
// int64: FMI 3 Int64 and Enumeration, held as a double (exact to 2^53).
// float32 to uint64: FMI 3's other numeric types, each held in a Cadmus
// variable of the same storage type (narrow_types.hpp).
enum class ValueType { real, integer, boolean, int64, float32, int8, uint8, int16, uint16, uint32, uint64 };
inline constexpr int value_type_count = 11;
// Reals and int64s live in the plant's double storage; integers and booleans
// in int32; the FMI 3 types float32 to uint64 in slots of their own type.
inline bool held_as_double(ValueType t) { return t == ValueType::real || t == ValueType::int64; }
inline bool held_narrow(ValueType t) { return t >= ValueType::float32; }

struct ModelVariable {
  std::string name;
  std::string description;
  std::uint32_t value_reference = 0;
  Causality causality = Causality::local;
  Variability variability = Variability::continuous;
  ValueType type = ValueType::real;
  std::string unit;
  std::optional<double> start;
  double min = -1.0 / 0.0;
  double max = 1.0 / 0.0;
  bool is_state = false;  // a continuous state (the derivative of another names it)
  // A String or Binary variable that is not an input: kept for the value
  // references and indices, not exposed (Cadmus variables are numbers); the
  // loader says so in the log. "" for every other.
  std::string left_out;
};

struct Interface {
  bool offered = false;
  std::string model_identifier;  // the binary's file name without .so
};

struct ModelDescription {
  std::filesystem::path file;  // where it was read from, for messages
  int fmi_version = 2;         // 2 or 3
  std::string version_text;    // the fmiVersion attribute as written
  std::string model_name;
  std::string description;
  std::string token;  // FMI 2 guid, FMI 3 instantiationToken
  Interface model_exchange, co_simulation;
  std::vector<ModelVariable> variables;
  // Indices into variables, in the order of the continuous-state vector
  // (ModelStructure's derivatives, FMI 2.0 section 2.2.8, FMI 3.0 section 2.4.8).
  std::vector<std::size_t> states;
  std::size_t event_indicators = 0;
  // Whether completedIntegratorStep must follow each integrator step: FMI 2
  // unless ModelExchange says completedIntegratorStepNotNeeded="true", FMI 3
  // only when it says needsCompletedIntegratorStep="true" (FMI 2.0 section
  // 3.3.1, FMI 3.0 section 3.2.1); an FMU that needs none asks for no step
  // events.
  bool completed_step_needed = true;
  std::optional<double> default_step_s;  // DefaultExperiment stepSize
  double default_start_s = 0.0;          // DefaultExperiment startTime: the FMU's time at the run's t = 0
  std::optional<double> default_stop_s;
};

// Throws cadmus::Error naming `fmu_name` (the .fmu the file came from) and what
// is wrong: not XML, an unknown fmiVersion, an undeclared value reference, a
// start outside its range, an unsupported feature.
ModelDescription read_model_description(const std::filesystem::path& xml, const std::string& fmu_name);

}  // namespace cadmus::fmi
