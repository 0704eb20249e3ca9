// A plant definition as read from plant.yaml: every declaration with the place
// it was written, so that later checks and the generated code's #line
// directives can point the user back at their own file.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "diagnostics.hpp"

namespace cadmus::plantdef {

// Sizes a plant file may declare (docs/plant-format.md). Every value becomes a
// member of the generated plant, a column of its recording and a field of the
// monitor's layout, so a length that only a typo makes (1e8) is refused when
// the file is checked, before anything of that size is allocated.
inline constexpr std::size_t max_array_length = 65536;    // elements of one array
inline constexpr std::size_t max_plant_values = 262144;   // values of all declarations
// The cache names a built plant's folder "<name>-<16 hex digits>"; a name this
// long keeps it well inside a file name's 255 bytes.
inline constexpr std::size_t max_plant_name_length = 128;
// The longest sampling period, as a scenario's times (1e7 s, about 116 days): a step of
// 1e308 s made every duration round to zero steps, a run that never ended.
inline constexpr double max_step_s = 1e7;

// C++ written by the user: an expression or a block of statements.
struct Code {
  std::string text;
  Location where;      // where the text starts
  bool present = false;
};

struct Declaration {
  std::string name;
  Location where;  // of the name
  plant::Kind kind = plant::Kind::state;
  plant::Type type = plant::Type::f64;
  std::size_t length = 1;
  bool is_array = false;
  std::vector<double> initial;  // `length` values (zeros when not given)
  std::string unit;
  std::string description;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

// An object from the model library (or any C++ type), constructed from
// `init` when the plant is created and again on reset.
struct ModelDeclaration {
  std::string name;
  Location where;
  Code type;
  Code init;
};

struct Output {
  Declaration declaration;
  Code expression;
};

struct Derivative {
  std::string state;
  Location where;  // of the state's name in `derivatives`
  Code expression;
};

struct Solver {
  std::string method = "rk4";  // euler, heun, rk4, abm4; "none" for a plant without states
  Location method_at;
  double step_s = 0.0;
  int substeps = 1;
  Location where;
};

struct PlantSpec {
  std::string file;  // as given by the user; used in #line directives
  std::string name;
  Location name_at;
  std::string description;
  Solver solver;
  std::vector<std::string> includes;
  std::vector<Declaration> states, inputs, disturbances, constants, parameters, variables;
  std::vector<ModelDeclaration> models;
  std::vector<Derivative> derivatives;
  Code algebraic, pre_solve, post_solve;
  std::vector<Output> outputs;
};

}  // namespace cadmus::plantdef
