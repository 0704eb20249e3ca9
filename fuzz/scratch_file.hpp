// The readers that take a path get the fuzzer's bytes through a file of this
// process's own, rewritten for each input.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace cadmus::fuzz {

inline std::filesystem::path scratch_file(const std::string& name, const std::uint8_t* data,
                                          std::size_t size) {
  static const std::filesystem::path folder = [] {
    auto f = std::filesystem::temp_directory_path() / ("cadmus_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(f);
    return f;
  }();
  const auto file = folder / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

}  // namespace cadmus::fuzz
