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
