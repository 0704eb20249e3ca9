// Helpers shared by the disturbance tests (tests/unit/model/test_disturbance_*.cpp):
// the cadmus::Error a call throws, message checks, and a scratch file per test.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus_test {

// The cadmus::Error that `make` throws; a test failure if it throws none.
template <class F>
cadmus::Error error_of(F&& make) {
  try {
    make();
  } catch (const cadmus::Error& e) {
    return e;
  }
  ADD_FAILURE() << "no cadmus::Error thrown";
  return cadmus::Error(cadmus::ErrorCode::invalid_argument, "");
}

// The message of an invalid_argument error that `make` throws.
template <class F>
std::string invalid_argument_message(F&& make) {
  const cadmus::Error e = error_of(make);
  EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument) << e.what();
  return e.what();
}

inline void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

// A path in a folder of its own for the running test, so tests never share files.
inline std::filesystem::path scratch_path(const std::string& name) {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(testing::TempDir()) / "cadmus_disturbance" /
                   (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace cadmus_test
