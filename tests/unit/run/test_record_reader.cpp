// The log reader on damaged files: a tail cut anywhere is ignored and
// measured, a corrupted chunk is skipped to the next intact one with the steps
// it held named, and a damaged header is an error that names the file and the
// byte offset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "cadmus/error.hpp"
#include "cadmus/record/log_format.hpp"
#include "cadmus/record/log_reader.hpp"
#include "cadmus/record/log_recorder.hpp"
#include "test_record_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cadmus::record;
using namespace cadmus::record::test;

constexpr std::size_t columns = 3;
constexpr std::size_t records_per_chunk = 32;  // 1024-byte chunks of 32-byte records
constexpr std::size_t chunks = 10;

// A clean log of `chunks` full records chunks and an end marker; its chunk
// boundaries follow from the format: each records chunk is 20 + 1024 + 4 bytes.
fs::path write_log(const ScratchDir& dir) {
  const fs::path file = dir / "clean.log";
  LogRecorderOptions o;
  o.max_chunk_bytes = 1024;
  o.flush_interval = std::chrono::hours(1);  // only full chunks, then the end marker
  LogRecorder recorder(file, layout_with(columns), {}, o);
  for (std::uint64_t k = 0; k < records_per_chunk * chunks; ++k)
    EXPECT_TRUE(recorder.push(awkward_record(k, columns)));
  recorder.close();
  return file;
}

std::vector<char> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::vector<char>& bytes, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(size));
}

constexpr std::size_t chunk_bytes = chunk_header_bytes + records_per_chunk * 32 + chunk_crc_bytes;

std::size_t header_bytes(const std::vector<char>& bytes) {
  std::size_t body = 0;
  for (int i = 0; i < 4; ++i)
    body |= std::size_t{static_cast<unsigned char>(bytes[12 + i])} << (8 * i);
  return log_preamble_bytes + body + 4;
}

void expect_records_intact(const LogReader& log, std::size_t count) {
  ASSERT_EQ(log.record_count(), count);
  for (std::size_t k = 0; k < count; ++k)
    for (std::size_t c = 0; c < columns; ++c)
      ASSERT_TRUE(same_bits(log.record(k)[c + 1], awkward(k, c))) << "record " << k;
}

TEST(RecordReader, ReadsTheCleanLogWhole) {
  ScratchDir dir;
  const auto file = write_log(dir);
  const auto bytes = bytes_of(file);
  const std::size_t end_chunk = chunk_header_bytes + end_payload_bytes + chunk_crc_bytes;
  ASSERT_EQ(bytes.size(), header_bytes(bytes) + chunks * chunk_bytes + end_chunk);
  const LogReader log(file);
  EXPECT_TRUE(log.complete());
  EXPECT_EQ(log.chunk_count(), chunks + 1);
  expect_records_intact(log, chunks * records_per_chunk);
}

TEST(RecordReader, ATailCutAnywhereIsIgnoredAndMeasured) {
  ScratchDir dir;
  const auto bytes = bytes_of(write_log(dir));
  const std::size_t first = header_bytes(bytes);
  const fs::path cut = dir / "cut.log";
  // Every cut inside chunk 4, and a few elsewhere: all complete chunks before
  // the cut are read, the rest is reported.
  std::vector<std::size_t> cuts;
  for (std::size_t b = 0; b < chunk_bytes; ++b) cuts.push_back(first + 4 * chunk_bytes + b);
  cuts.push_back(first + 1);
  cuts.push_back(first + chunks * chunk_bytes + 7);  // inside the end marker
  for (const std::size_t size : cuts) {
    write_bytes(cut, bytes, size);
    const LogReader log(cut);
    const std::size_t whole = std::min((size - first) / chunk_bytes, chunks);
    const std::size_t valid = first + whole * chunk_bytes;
    EXPECT_FALSE(log.complete());
    EXPECT_FALSE(log.end().has_value());
    EXPECT_EQ(log.chunk_count(), whole) << "cut at " << size;
    EXPECT_EQ(log.valid_bytes(), valid);
    EXPECT_EQ(log.ignored_bytes(), size - valid);
    if (size > valid) {
      EXPECT_NE(log.tail_problem().find("at offset " + std::to_string(valid) + ": truncated"),
                std::string::npos)
          << log.tail_problem();
    }
    expect_records_intact(log, whole * records_per_chunk);
  }
}

void expect_records_from(const LogReader& log, std::size_t at, std::size_t first_k, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t c = 0; c < columns; ++c)
      ASSERT_TRUE(same_bits(log.record(at + i)[c + 1], awkward(first_k + i, c))) << "record " << first_k + i;
}

TEST(RecordReader, AFlippedBitSkipsItsChunkAndNamesTheStepsLost) {
  ScratchDir dir;
  const auto clean = bytes_of(write_log(dir));
  const std::size_t first = header_bytes(clean);
  const fs::path bad = dir / "bad.log";
  // One bit in chunk 6's header (sequence), payload, and checksum.
  for (const std::size_t within : {std::size_t{5}, std::size_t{300}, chunk_bytes - 1}) {
    auto bytes = clean;
    const std::size_t at = first + 6 * chunk_bytes;
    bytes[at + within] = static_cast<char>(bytes[at + within] ^ 0x10);
    write_bytes(bad, bytes, bytes.size());
    const LogReader log(bad);
    EXPECT_EQ(log.chunk_count(), chunks);  // 0-5, 7-9 and the end marker
    EXPECT_TRUE(log.end().has_value());    // found after the damage
    EXPECT_TRUE(log.damaged());
    EXPECT_FALSE(log.complete());
    EXPECT_EQ(log.valid_bytes(), bytes.size() - chunk_bytes);
    EXPECT_EQ(log.ignored_bytes(), chunk_bytes);
    ASSERT_EQ(log.gaps().size(), 1u);
    const LogGap& g = log.gaps()[0];
    EXPECT_EQ(g.offset, at);
    EXPECT_EQ(g.bytes, chunk_bytes);
    EXPECT_EQ(g.chunks_missing, 1u);
    EXPECT_EQ(g.first_step_lost, 6 * records_per_chunk);
    EXPECT_EQ(g.last_step_lost, 7 * records_per_chunk - 1);
    EXPECT_NE(g.describe().find("chunk 6 at offset " + std::to_string(at)), std::string::npos) << g.describe();
    EXPECT_NE(g.describe().find("steps 192 to 223 lost"), std::string::npos) << g.describe();
    ASSERT_EQ(log.record_count(), (chunks - 1) * records_per_chunk);
    expect_records_from(log, 0, 0, 6 * records_per_chunk);
    expect_records_from(log, 6 * records_per_chunk, 7 * records_per_chunk, 3 * records_per_chunk);
  }
}

TEST(RecordReader, ADamagedLengthThatLooksLikeATruncationIsSkippedWhenMoreFollows) {
  ScratchDir dir;
  auto bytes = bytes_of(write_log(dir));
  const std::size_t at = header_bytes(bytes) + 2 * chunk_bytes;
  bytes[at + 19] = static_cast<char>(0x7F);  // chunk 2's payload length: 2 GiB, past the end
  write_bytes(dir / "long.log", bytes, bytes.size());
  const LogReader log(dir / "long.log");
  ASSERT_EQ(log.gaps().size(), 1u);
  EXPECT_EQ(log.gaps()[0].offset, at);
  EXPECT_EQ(log.gaps()[0].first_step_lost, 2 * records_per_chunk);
  EXPECT_EQ(log.gaps()[0].last_step_lost, 3 * records_per_chunk - 1);
  EXPECT_TRUE(log.tail_problem().empty()) << log.tail_problem();
  EXPECT_TRUE(log.end().has_value());
}

TEST(RecordReader, TwoDamagedStretchesAndABadLastChunkBeforeTheEndMarker) {
  ScratchDir dir;
  auto bytes = bytes_of(write_log(dir));
  const std::size_t first = header_bytes(bytes);
  for (const std::size_t chunk : {1u, 2u, 9u}) bytes[first + chunk * chunk_bytes + 100] ^= 0x01;
  write_bytes(dir / "two.log", bytes, bytes.size());
  const LogReader log(dir / "two.log");
  ASSERT_EQ(log.gaps().size(), 2u);
  EXPECT_EQ(log.gaps()[0].bytes, 2 * chunk_bytes);  // chunks 1 and 2, one stretch
  EXPECT_EQ(log.gaps()[0].chunks_missing, 2u);
  EXPECT_EQ(log.gaps()[0].first_step_lost, 32);
  EXPECT_EQ(log.gaps()[0].last_step_lost, 95);
  // The last records chunk: no record after it, but the end marker's count says how many.
  EXPECT_EQ(log.gaps()[1].first_step_lost, 9 * 32);
  EXPECT_EQ(log.gaps()[1].last_step_lost, 10 * 32 - 1);
  EXPECT_EQ(log.record_count(), 7 * records_per_chunk);
}

TEST(RecordReader, DamageWithNothingIntactAfterLosesTheRestAndSaysSo) {
  ScratchDir dir;
  auto bytes = bytes_of(write_log(dir));
  const std::size_t first = header_bytes(bytes);
  // Chunk 8 damaged, and the magic of every chunk after it too.
  bytes[first + 8 * chunk_bytes + 50] ^= 0x01;
  for (std::size_t c = 9; c <= chunks; ++c) bytes[first + c * chunk_bytes] = 'X';
  write_bytes(dir / "rest.log", bytes, bytes.size());
  const LogReader log(dir / "rest.log");
  ASSERT_EQ(log.gaps().size(), 1u);
  EXPECT_TRUE(log.gaps()[0].to_end);
  EXPECT_EQ(log.gaps()[0].bytes, bytes.size() - (first + 8 * chunk_bytes));
  EXPECT_NE(log.gaps()[0].describe().find("the records from step 256 on are lost"), std::string::npos)
      << log.gaps()[0].describe();
  EXPECT_FALSE(log.end().has_value());
  EXPECT_FALSE(log.tail_problem().empty());
}

TEST(RecordReader, BytesAfterTheEndMarkerAreReported) {
  ScratchDir dir;
  auto bytes = bytes_of(write_log(dir));
  const std::size_t clean_size = bytes.size();
  bytes.insert(bytes.end(), 13, 'x');
  write_bytes(dir / "more.log", bytes, bytes.size());
  const LogReader log(dir / "more.log");
  EXPECT_TRUE(log.end().has_value());
  EXPECT_FALSE(log.complete());
  EXPECT_EQ(log.ignored_bytes(), 13u);
  EXPECT_NE(log.tail_problem().find("13 bytes after the end marker at offset " +
                                    std::to_string(clean_size)),
            std::string::npos)
      << log.tail_problem();
}

void expect_header_error(const fs::path& file, const std::string& needle) {
  try {
    const LogReader log(file);
    FAIL() << "read a log whose header is damaged: " << needle;
  } catch (const cadmus::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("recording '" + file.string() + "'"), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(RecordReader, ADamagedHeaderIsAnErrorNamingFileAndOffset) {
  ScratchDir dir;
  const auto clean = bytes_of(write_log(dir));
  const std::size_t header = header_bytes(clean);
  const fs::path bad = dir / "bad.log";

  auto bytes = clean;
  bytes[3] = 'X';
  write_bytes(bad, bytes, bytes.size());
  expect_header_error(bad, "not a Cadmus log: bad magic (expected \"CADMUSLG\") at offset 0");

  bytes = clean;
  bytes[8] = 2;
  write_bytes(bad, bytes, bytes.size());
  expect_header_error(bad, "format version 2 is not supported (this reader: 1) at offset 8");

  bytes = clean;
  bytes[40] = static_cast<char>(bytes[40] ^ 1);
  write_bytes(bad, bytes, bytes.size());
  expect_header_error(bad, "header checksum mismatch");
  expect_header_error(bad, "at offset " + std::to_string(header - 4));

  write_bytes(bad, clean, header - 1);
  expect_header_error(bad, "header truncated");
  expect_header_error(bad, "at offset 16");

  write_bytes(bad, clean, 9);
  expect_header_error(bad, "header truncated: the file has 9 bytes, fewer than 16 at offset 9");

  expect_header_error(dir / "missing.log", "cannot open (No such file or directory) at offset 0");
}

TEST(RecordReader, AKindOutOfRangeIsAnErrorEvenWithAGoodChecksum) {
  ScratchDir dir;
  auto bytes = bytes_of(write_log(dir));
  const std::size_t header = header_bytes(bytes);
  // Column 0 is "c0" in "N m": its kind byte follows those two strings.
  const std::vector<char> column0{2, 0, 0, 0, 'c', '0', 3, 0, 0, 0, 'N', ' ', 'm'};
  const auto at = static_cast<std::size_t>(
      std::search(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(header),
                  column0.begin(), column0.end()) -
      bytes.begin() + static_cast<std::ptrdiff_t>(column0.size()));
  ASSERT_LT(at, header);
  bytes[at] = 9;
  const auto* block = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint32_t crc = crc32({block, header - 4});
  for (int i = 0; i < 4; ++i) bytes[header - 4 + i] = static_cast<char>(crc >> (8 * i));
  write_bytes(dir / "kind.log", bytes, bytes.size());
  expect_header_error(dir / "kind.log",
                      "column 0 ('c0'): kind 9 is not one of 0..6 at offset " + std::to_string(at));
}

TEST(RecordReader, AHeaderStepThatIsNotAPositivePeriodIsRefused) {
  ScratchDir dir;
  const auto clean = bytes_of(write_log(dir));
  const std::size_t header = header_bytes(clean);
  for (const double step : {0.0, -1e-3, std::nan("")}) {
    auto bytes = clean;
    std::memcpy(bytes.data() + log_preamble_bytes, &step, sizeof step);  // the body's first field
    const auto* block = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::uint32_t crc = crc32({block, header - 4});
    for (int i = 0; i < 4; ++i) bytes[header - 4 + i] = static_cast<char>(crc >> (8 * i));
    write_bytes(dir / "step.log", bytes, bytes.size());
    expect_header_error(dir / "step.log", "not a positive finite period at offset 16");
  }
}

}  // namespace
