// Raw little-endian float32 files (float32_file.hpp): read whole, decoded byte
// by byte so the result does not depend on the host's byte order.
#include <array>
#include <bit>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/float32_file.hpp"

namespace cadmus::model {
namespace {

std::string describe(const std::filesystem::path& path) {
  return "float32 file '" + path.string() + "'";
}

std::vector<char> read_bytes(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    const std::string why = error ? error.message() : "no such regular file";
    throw Error(ErrorCode::invalid_argument,
                describe(path) + ": cannot read (" + why + "), found 0 samples");
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    throw Error(ErrorCode::invalid_argument, describe(path) + ": read failed, found 0 samples");
  }
  return bytes;
}

float decode_little_endian(const char* b) noexcept {
  std::uint32_t bits = 0;
  for (int i = 3; i >= 0; --i) bits = (bits << 8) | static_cast<unsigned char>(b[i]);
  return std::bit_cast<float>(bits);
}

std::array<char, 4> encode_little_endian(float value) noexcept {
  const auto bits = std::bit_cast<std::uint32_t>(value);
  std::array<char, 4> out{};
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((bits >> (8 * i)) & 0xffU);
  return out;
}

}  // namespace

std::vector<float> read_float32_file(const std::filesystem::path& path) {
  const std::vector<char> bytes = read_bytes(path);
  if (bytes.empty()) {
    throw Error(ErrorCode::invalid_argument, describe(path) + ": empty, found 0 samples");
  }
  if (bytes.size() % 4 != 0) {
    throw Error(ErrorCode::invalid_argument,
                describe(path) + ": " + std::to_string(bytes.size()) +
                    " bytes is not a whole number of 4-byte samples (found " +
                    std::to_string(bytes.size() / 4) + " samples and " +
                    std::to_string(bytes.size() % 4) + " stray bytes)");
  }
  std::vector<float> values(bytes.size() / 4);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = decode_little_endian(&bytes[4 * i]);
  return values;
}

void write_float32_file(const std::filesystem::path& path, std::span<const float> values) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  for (const float v : values) {
    const auto b = encode_little_endian(v);
    out.write(b.data(), b.size());
  }
  out.close();
  if (!out) {
    throw Error(ErrorCode::invalid_argument,
                describe(path) + ": cannot write " + std::to_string(values.size()) + " samples");
  }
}

RecordedSource load_float32_source(const std::filesystem::path& path, const RecordWindow& window,
                                   double step_s) {
  const std::vector<float> file = read_float32_file(path);
  // float -> double is exact, so no information is lost by storing doubles.
  return RecordedSource(std::vector<double>(file.begin(), file.end()), window, step_s,
                        describe(path));
}

}  // namespace cadmus::model
