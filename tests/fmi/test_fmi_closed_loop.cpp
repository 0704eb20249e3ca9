// An FMU plant in lockstep with the reference controller over UDP on the
// loopback interface: the controller's PI loop settles the first_order FMU
// on its setpoint, and every recorded step is the FMU's exact response to the
// command the controller sent for it (y' = u + (y - u) e^(-h/tau)).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cadmus/session.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::vector<double>> read_csv(const fs::path& file, std::vector<std::string>& header) {
  std::ifstream in(file);
  std::string line, cell;
  std::getline(in, line);
  std::stringstream h(line);
  while (std::getline(h, cell, ',')) header.push_back(cell);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    while (std::getline(s, cell, ',')) row.push_back(cell.empty() ? NAN : std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

class ClosedLoop : public ::testing::TestWithParam<int> {};
INSTANTIATE_TEST_SUITE_P(Fmi, ClosedLoop, ::testing::Values(2, 3), [](const auto& info) {
  return "fmi" + std::to_string(info.param);
});

TEST_P(ClosedLoop, AnFmuPlantRunsInLockstepWithAControllerOverUdp) {
  const std::string v = std::to_string(GetParam());
  const fs::path out = fs::path(CADMUS_BINARY_DIR) / "tests" / ("fmu_closed_loop_fmi" + v + ".csv");
  fs::remove(out);
  const std::string yaml =
      "plant: " + std::string(CADMUS_FMU_DIR) + "/first_order_fmi" + v + ".fmu\n"
      "fmu: {step: 0.001}\n"
      "clock: {mode: lockstep, stall_timeout: 5}\n"
      "link: {transport: udp, bind: 127.0.0.1, port: 0}\n"
      "registers:\n"
      "  0: {direction: command, encoding: signed, scale: 0.001, variable: u}\n"
      "  1: {direction: sensor, encoding: signed, scale: 0.0001, variable: y}\n"
      "duration: 3\n"
      "record: {file: " + out.string() + ", variables: [u, y]}\n"
      "controller:\n"
      "  command: [" CADMUS_CONTROLLER ", --config, " CADMUS_SOURCE_DIR "/tests/fmi/first_order_pi.conf, --udp, "
      "\"127.0.0.1:{port}\"]\n";
  auto s = cadmus::Session::open_text(yaml, fs::path(CADMUS_BINARY_DIR) / "tests");
  const auto status = s.run();
  s.finish();
  ASSERT_EQ(status, cadmus::run::RunStatus::finished) << s.report().reason;
  std::vector<std::string> header;
  const auto rows = read_csv(out, header);
  ASSERT_EQ(rows.size(), 3001u);
  ASSERT_GE(header.size(), 3u);
  EXPECT_EQ(header[1], "u");
  EXPECT_EQ(header[2], "y");
  const double decay = std::exp(-0.001 / 0.5);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double u = rows[k][1];
    EXPECT_NEAR(rows[k][2], u + (rows[k - 1][2] - u) * decay, 1e-12) << "step " << k;
  }
  EXPECT_NEAR(rows.back()[2], 1.0, 2e-3) << "the PI loop settles y on the setpoint";
  EXPECT_GT(std::abs(rows[10][1]), 0.5) << "the controller's commands reached the FMU";
}

}  // namespace
