#include "assignment.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "cadmus/error.hpp"
#include "plantdef/names.hpp"

namespace cadmus {
namespace {

[[noreturn]] void refuse(const std::string& origin, const std::string& why) {
  throw Error(ErrorCode::validation, origin + ": " + why);
}

}  // namespace

Assignment resolve_name(const plant::Plant& plant, std::string_view text, const std::string& origin) {
  Assignment a;
  a.name = std::string(text);
  if (const auto bracket = a.name.find('['); bracket != std::string::npos) {
    const std::string index = a.name.substr(bracket + 1, a.name.size() - bracket - 2);
    if (a.name.back() != ']' || index.empty() || index.find_first_not_of("0123456789") != std::string::npos) {
      refuse(origin, "'" + a.name + "' must be a name or name[index]");
    }
    a.element = std::stoul(index);
    a.name = a.name.substr(0, bracket);
  }
  try {
    a.variable = plant.index_of(a.name);
    (void)plant.handle(a.variable, a.element);  // checks the element
  } catch (const Error& e) {
    std::vector<std::string> names;
    for (const auto& v : plant.variables()) names.push_back(v.name);
    const auto near = plantdef::closest(a.name, names);
    refuse(origin, std::string(e.what()) + (near.empty() || near == a.name ? "" : "; did you mean '" + near + "'?"));
  }
  a.kind = plant.variables()[a.variable].kind;
  return a;
}

Assignment parse_assignment(const plant::Plant& plant, const std::string& text, const std::string& origin) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    refuse(origin, "'" + text + "': expected name=value or name[index]=value");
  }
  // The name first: an unknown name is the first thing to say.
  Assignment a = resolve_name(plant, std::string_view(text).substr(0, eq), origin + " " + text.substr(0, eq));
  const std::string value = text.substr(eq + 1);
  char* end = nullptr;
  a.value = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(a.value)) {
    refuse(origin + " " + text.substr(0, eq), "'" + value + "' is not a finite number");
  }
  check_assignment(plant, a, origin + " " + text.substr(0, eq));
  return a;
}

void check_assignment(const plant::Plant& plant, const Assignment& a, const std::string& origin) {
  const auto& info = plant.variables()[a.variable];
  if (info.kind == plant::Kind::constant || info.kind == plant::Kind::output) {
    refuse(origin, fmt::format("{} {} cannot be set{}", info.kind == plant::Kind::output ? "an" : "a",
                               plant::to_string(info.kind),
                               info.kind == plant::Kind::constant ? "; declare it as a parameter" : ""));
  }
  if (!std::isfinite(a.value)) refuse(origin, fmt::format("{} is not a finite number", a.value));
  if (const auto problem = plant::range_problem(info, a.value); !problem.empty()) refuse(origin, problem);
}

run::Command variable_command(run::CommandKind kind, const Assignment& a, double value) {
  run::Command c;
  c.kind = kind;
  c.variable = static_cast<std::uint32_t>(a.variable);
  c.element = static_cast<std::uint32_t>(a.element);
  c.value = value;
  return c;
}

}  // namespace cadmus
