// Every malformed plant under tests/plantdef/bad/ carries its expected
// problem in its first line, "# expect: LINE:COLUMN: message"; checking the
// file must report exactly that location with that message (among others).
// Every file under tests/plantdef/good/ must check clean.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scenario/parse_scenario.hpp"
#include "plantdef/generate_plant.hpp"
#include "plantdef/parse_plant.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> yaml_files(const std::string& folder) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(CADMUS_SOURCE_DIR) / folder)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string expectation(const fs::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  return first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : "";
}

TEST(PlantCorpus, EveryMalformedFileReportsItsProblemWhereItIs) {
  const auto files = yaml_files("tests/plantdef/bad");
  ASSERT_GE(files.size(), 25u);
  for (const auto& file : files) {
    const std::string expected = expectation(file);
    ASSERT_FALSE(expected.empty()) << file << " has no '# expect:' first line";
    cadmus::plantdef::Diagnostics d(file.string());
    cadmus::plantdef::PlantSpec spec;
    EXPECT_FALSE(cadmus::plantdef::check_plant(file, d, spec)) << file << " passed the check";
    const std::string report = d.format();
    EXPECT_NE(report.find(file.string() + ":" + expected), std::string::npos)
        << file.filename() << "\n expected: " << expected << "\n got:\n" << report;
  }
}

TEST(PlantCorpus, EveryGoodFileChecksClean) {
  for (const auto& file : yaml_files("tests/plantdef/good")) {
    cadmus::plantdef::Diagnostics d(file.string());
    cadmus::plantdef::PlantSpec spec;
    EXPECT_TRUE(cadmus::plantdef::check_plant(file, d, spec)) << d.format();
  }
}

// The plants the project ships (scenario files, with a top-level `plant:`, are not plants).
TEST(PlantCorpus, EveryShippedPlantChecksClean) {
  int plants = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(CADMUS_SOURCE_DIR) / "scenarios")) {
    const auto& p = e.path();
    if (p.extension() != ".yaml" || cadmus::scenario::looks_like_scenario(p)) continue;
    cadmus::plantdef::Diagnostics d(p.string());
    cadmus::plantdef::PlantSpec spec;
    EXPECT_TRUE(cadmus::plantdef::check_plant(p, d, spec)) << d.format();
    ++plants;
  }
  EXPECT_GE(plants, 5);
}

TEST(PlantCorpus, AMissingFileIsNamed) {
  cadmus::plantdef::Diagnostics d("no/such/plant.yaml");
  cadmus::plantdef::PlantSpec spec;
  EXPECT_FALSE(cadmus::plantdef::check_plant("no/such/plant.yaml", d, spec));
  EXPECT_NE(d.format().find("no/such/plant.yaml: cannot open plant file"), std::string::npos);
}

}  // namespace

namespace {

// The C++ generated for a plant with one array of zeros of `length` elements.
std::string generated_with_array(std::size_t length) {
  const auto file = fs::path(CADMUS_BINARY_DIR) / "tests" / "array_of_zeros.yaml";
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "name: arrays\nsolver: {method: rk4, step: 0.001}\nstates:\n  x: 0\n"
                         "variables:\n  history: {type: uint16, length: " << length << "}\n"
                         "derivatives:\n  x: -x\n";
  cadmus::plantdef::Diagnostics d(file.string());
  cadmus::plantdef::PlantSpec spec;
  EXPECT_TRUE(cadmus::plantdef::check_plant(file, d, spec)) << d.format();
  return cadmus::plantdef::generate_plant(spec, "plant.cpp");
}

}  // namespace

// An array given by its length alone is zeros; its source must not grow with it (it once
// held one literal per element: 65536 of them for the longest array a plant may have).
TEST(PlantCorpus, AnArrayOfZerosGeneratesTheSameSourceWhateverItsLength) {
  const auto short_one = generated_with_array(3);
  auto long_one = generated_with_array(cadmus::plantdef::max_array_length);
  EXPECT_NE(long_one.find("std::array<std::uint16_t, 65536> history = std::array<std::uint16_t, 65536>{};"),
            std::string::npos);
  // Where the length is written (the storage type, the variable table) is all that differs.
  for (auto at = long_one.find("65536"); at != std::string::npos; at = long_one.find("65536", at)) {
    long_one.replace(at, 5, "3");
  }
  EXPECT_EQ(long_one, short_one);
}
