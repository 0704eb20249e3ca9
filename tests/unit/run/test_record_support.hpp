// Shared by the recording tests: a small layout, a producer thread, awkward
// values with known bit patterns, and a scratch folder per test.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cadmus/record/log_recorder.hpp"
#include "cadmus/run/record_sink.hpp"

namespace cadmus::record::test {

inline std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Any 64-bit pattern, NaN payloads and infinities included: the log must keep
// every bit. Column c of record k; the time is k x 1 ms.
inline double awkward(std::uint64_t k, std::size_t c) {
  return std::bit_cast<double>(splitmix64(k * 1000 + c));
}
inline double step_time(std::uint64_t k) { return static_cast<double>(k) * 1e-3; }

inline run::RecordLayout layout_with(std::size_t columns) {
  run::RecordLayout l;
  l.plant_name = "test plant";
  l.scenario_file = "scenarios/test/recording.yaml";
  l.seed = 0xDEADBEEFCAFEF00Dull;
  l.step_s = 1e-3;
  for (std::size_t c = 0; c < columns; ++c) {
    l.columns.push_back({"c" + std::to_string(c), c % 2 ? "rad/s" : "N m",
                         c % 2 ? plant::Kind::state : plant::Kind::input,
                         c % 3 ? plant::Type::f64 : plant::Type::i32});
  }
  l.scenario_events = {"load step", "sensor bias on"};
  return l;
}

inline std::vector<double> awkward_record(std::uint64_t k, std::size_t columns) {
  std::vector<double> r(columns + 1);
  r[0] = step_time(k);
  for (std::size_t c = 0; c < columns; ++c) r[c + 1] = awkward(k, c);
  return r;
}

inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// A fresh folder under the system's temporary one, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("cadmus_record_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" +
             info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const {
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace cadmus::record::test
