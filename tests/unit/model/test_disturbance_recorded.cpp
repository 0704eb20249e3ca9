// Pre-recorded disturbances: raw little-endian float32 files (listing B.17's
// format, read whole) and the window/end rules of RecordedSource.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/float32_file.hpp"
#include "cadmus/model/disturbance/recorded_source.hpp"
#include "test_disturbance_support.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::model::load_float32_source;
using cadmus::model::read_float32_file;
using cadmus::model::RecordedSource;
using cadmus::model::RecordEnd;
using cadmus::model::RecordWindow;
using cadmus::model::write_float32_file;

constexpr double h = 1e-3;

using cadmus_test::error_of;
using cadmus_test::expect_contains;
const auto scratch = cadmus_test::scratch_path;

void write_bytes(const fs::path& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

fs::path ramp_file(int n) {  // samples 0, 1, ..., n-1
  std::vector<float> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = static_cast<float>(i);
  const auto path = scratch("ramp.dat");
  write_float32_file(path, v);
  return path;
}

// The fixture disturbance_numpy_float32_file (tests/integration/disturbance.cmake)
// writes these with numpy; ctest runs it before this test.
TEST(Float32FileFromNumpy, ReadsEveryBitPattern) {
  const fs::path prefix = fs::path(CADMUS_BINARY_DIR) / "tests/disturbance/numpy_float32";
  std::ifstream list(prefix.string() + ".txt");
  ASSERT_TRUE(list) << "missing " << prefix << ".txt: run `ctest -R Float32FileFromNumpy`";
  std::vector<std::uint32_t> expected;
  for (std::string line; std::getline(list, line);) {
    expected.push_back(static_cast<std::uint32_t>(std::stoul(line, nullptr, 16)));
  }
  ASSERT_GT(expected.size(), 1000U);
  // The list opens with +0, -0 and 1.0, and holds subnormals: the cases a
  // reader that went through text, or flushed subnormals to zero, would break.
  EXPECT_EQ(expected[0], 0x00000000U);
  EXPECT_EQ(expected[1], 0x80000000U);
  EXPECT_EQ(expected[2], 0x3f800000U);
  EXPECT_NE(std::find(expected.begin(), expected.end(), 0x00000001U), expected.end());

  auto source = load_float32_source(prefix.string() + ".dat", {}, h);
  ASSERT_EQ(source.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const double value = source.sample(static_cast<std::int64_t>(k));
    ASSERT_EQ(std::bit_cast<std::uint32_t>(static_cast<float>(value)), expected[k])
        << "sample " << k << " read as " << value;
  }
}

TEST(Float32File, DecodesLittleEndianWhateverTheHost) {
  // 1.0f = 0x3f800000 and -2.5f = 0xc0200000, least significant byte first.
  const auto path = scratch("two.dat");
  write_bytes(path, {0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x20, 0xc0});
  EXPECT_EQ(read_float32_file(path), (std::vector<float>{1.0f, -2.5f}));
}

TEST(Float32File, WriteThenReadIsExact) {
  const std::vector<float> v{0.1f, -0.0f, std::numeric_limits<float>::denorm_min(), 4000.0f,
                             -std::numeric_limits<float>::max()};
  const auto path = scratch("round_trip.dat");
  write_float32_file(path, v);
  EXPECT_EQ(fs::file_size(path), 4 * v.size());
  const auto back = read_float32_file(path);
  ASSERT_EQ(back.size(), v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(back[i]), std::bit_cast<std::uint32_t>(v[i]));
  }
}

TEST(Float32File, MissingFileNamesItAndFoundNothing) {
  const auto path = scratch("absent.dat");
  const auto e = error_of([&] { (void)load_float32_source(path, {}, h); });
  EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
  expect_contains(e.what(), path.string());
  expect_contains(e.what(), "found 0 samples");
}

TEST(Float32File, EmptyFileNamesItAndFoundNothing) {
  const auto path = scratch("empty.dat");
  write_bytes(path, {});
  const auto e = error_of([&] { (void)load_float32_source(path, {}, h); });
  expect_contains(e.what(), path.string());
  expect_contains(e.what(), "found 0 samples");
}

TEST(Float32File, PartialSampleIsRefused) {
  const auto path = scratch("ragged.dat");
  write_bytes(path, {0, 0, 0x80, 0x3f, 0, 0, 0x80, 0x3f, 1, 2});
  const auto e = error_of([&] { (void)read_float32_file(path); });
  expect_contains(e.what(), "found 2 samples and 2 stray bytes");
}

TEST(Float32File, ShortFileNamesWhatItFoundAndWhatWasAsked) {
  const auto path = ramp_file(100);
  const auto e =
      error_of([&] { (void)load_float32_source(path, {.start_sample = 50, .count = 60}, h); });
  EXPECT_EQ(e.code(), cadmus::ErrorCode::size_mismatch);
  const std::string m = e.what();
  expect_contains(m, path.string());
  expect_contains(m, "found 100 samples");
  expect_contains(m, "start offset 50 + count 60");

  const auto past = error_of([&] { (void)load_float32_source(path, {.start_sample = 100}, h); });
  EXPECT_EQ(past.code(), cadmus::ErrorCode::size_mismatch);
  expect_contains(past.what(), "found 100 samples, none after the start offset 100");
  // Exactly enough is fine.
  EXPECT_EQ(load_float32_source(path, {.start_sample = 40, .count = 60}, h).size(), 60U);
}

TEST(Float32File, NonFiniteSampleIsRefusedByIndex) {
  const auto path = scratch("nan.dat");
  write_float32_file(path, std::vector<float>{1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN()});
  const auto e = error_of([&] { (void)load_float32_source(path, {}, h); });
  expect_contains(e.what(), "sample 2");
}

TEST(RecordedSource, WindowRepeatsPeriodically) {
  auto s = load_float32_source(ramp_file(10), {.start_sample = 3, .count = 4}, h);
  const double expected[] = {3, 4, 5, 6, 3, 4, 5, 6, 3};
  for (int k = 0; k < 9; ++k) EXPECT_EQ(s.sample(k), expected[k]) << "step " << k;
  EXPECT_EQ(s.sample(-1), 6.0);  // the periodic continuation runs backwards too
  EXPECT_EQ(s.sample(4'000'000'001), 4.0);
}

TEST(RecordedSource, HoldKeepsTheLastValue) {
  auto s = load_float32_source(ramp_file(10),
                               {.start_sample = 3, .count = 4, .end = RecordEnd::hold_last}, h);
  const double expected[] = {3, 4, 5, 6, 6, 6, 6};
  for (int k = 0; k < 7; ++k) EXPECT_EQ(s.sample(k), expected[k]) << "step " << k;
  EXPECT_EQ(s.sample(1'000'000), 6.0);
  EXPECT_EQ(s.sample(-5), 3.0);
}

TEST(RecordedSource, DefaultWindowPlaysTheWholeRecordAndResamplesAlike) {
  auto s = load_float32_source(ramp_file(10), {}, h);
  EXPECT_EQ(s.size(), 10U);
  EXPECT_EQ(s.sample(7), 7.0);
  EXPECT_EQ(s.sample(7), 7.0);  // re-sampling a step changes nothing
  EXPECT_EQ(s.sample(10), 0.0);
  EXPECT_DOUBLE_EQ(s.time_s(7), 7e-3);
}

TEST(RecordedSource, RefusesBadWindows) {
  const std::vector<double> r{1, 2, 3};
  EXPECT_THROW(RecordedSource(r, {.start_sample = -1}, h, "r"), cadmus::Error);
  EXPECT_THROW(RecordedSource(r, {.count = 0}, h, "r"), cadmus::Error);
  EXPECT_THROW(RecordedSource({}, {}, h, "r"), cadmus::Error);
  EXPECT_THROW(RecordedSource(r, {}, 0.0, "r"), cadmus::Error);
  EXPECT_THROW(RecordedSource(r, {.count = std::numeric_limits<std::int64_t>::max()}, h, "r"),
               cadmus::Error);
}

}  // namespace
