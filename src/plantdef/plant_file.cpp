#include "cadmus/plantdef/plant_file.hpp"

#include "build_plant.hpp"
#include "parse_plant.hpp"

namespace cadmus::plant {
namespace {

namespace fs = std::filesystem;

std::vector<Diagnostic> checked(const fs::path& file, plantdef::PlantSpec& spec) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) return {{file.string(), 0, 0, "is a folder, not a plant file"}};
  if (!fs::exists(file, ec)) return {{file.string(), 0, 0, "no such file"}};
  plantdef::Diagnostics d(file.string());
  if (plantdef::check_plant(file, d, spec)) return {};
  return d.data();
}

}  // namespace

std::vector<Diagnostic> check_file(const fs::path& file) {
  plantdef::PlantSpec spec;
  return checked(file, spec);
}

BuiltPlant build_file(const fs::path& file) {
  plantdef::PlantSpec spec;
  auto problems = checked(file, spec);
  if (!problems.empty()) {
    const bool missing = problems.size() == 1 && problems[0].line == 0 &&
                         (problems[0].message == "no such file" || problems[0].message.rfind("is a folder", 0) == 0);
    const bool syntax = problems[0].message.rfind("not valid YAML", 0) == 0;
    throw Error(missing ? ErrorCode::file_not_found : syntax ? ErrorCode::parse : ErrorCode::validation,
                std::move(problems));
  }
  const auto built = plantdef::build_plant(spec, plantdef::default_build_options());
  return {spec.name, built.shared_object, built.cached};
}

}  // namespace cadmus::plant
