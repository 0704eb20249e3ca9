// Raw little-endian float32 disturbance files, the format of the thesis's
// generator script (listing B.24) and runtime (B.11, B.17): no header, 4 bytes a sample.
#pragma once

#include <filesystem>
#include <span>
#include <vector>

#include "cadmus/model/disturbance/recorded_source.hpp"

namespace cadmus::model {

// The whole file, decoded little-endian whatever the host's byte order.
// Throws cadmus::Error naming the file and the samples found when it cannot be
// read, is empty, or its size is not a whole number of 4-byte samples.
[[nodiscard]] std::vector<float> read_float32_file(const std::filesystem::path& path);

// Writes the values as raw little-endian float32; throws cadmus::Error when
// the file cannot be written.
void write_float32_file(const std::filesystem::path& path, std::span<const float> values);

// A recorded source over a window of the file, read entirely here. Every
// float32 value is exactly representable as a double, so sample(k) cast back
// to float gives the file's bit pattern. Besides read_float32_file's errors,
// throws size_mismatch for a file shorter than start offset + count, and
// invalid_argument for a NaN or infinite sample (naming its index).
[[nodiscard]] RecordedSource load_float32_source(const std::filesystem::path& path,
                                                 const RecordWindow& window, double step_s);

}  // namespace cadmus::model
