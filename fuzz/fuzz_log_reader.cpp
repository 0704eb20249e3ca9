// The recording's reader and its exporters: any file, with the header's and
// every chunk's CRC-32 fixed up first (docs/recording.md "Checksum"), so that
// the fuzzer reaches the parsing behind them instead of failing every
// checksum. A log the reader takes must be exportable: the plan, the event
// texts and the CSV export run on it and must agree with its counts.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/record/csv_export.hpp"
#include "cadmus/record/export_selection.hpp"
#include "cadmus/record/log_format.hpp"
#include "cadmus/record/log_reader.hpp"
#include "fuzz_support.hpp"
#include "scratch_file.hpp"

namespace fs = std::filesystem;
using cadmus::fuzz::require;
namespace rec = cadmus::record;

namespace {

std::uint32_t get_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

// The CRC after [from, to) written at `to`, when the bytes are there.
bool seal(std::vector<std::uint8_t>& b, std::size_t from, std::size_t to) {
  if (to > b.size() || b.size() - to < 4) return false;
  put_u32(b.data() + to, rec::crc32({b.data() + from, to - from}));
  return true;
}

void fix_checksums(std::vector<std::uint8_t>& b) {
  if (b.size() < rec::log_preamble_bytes) return;
  const std::size_t body = get_u32(b.data() + 12);
  if (body > b.size()) return;
  std::size_t at = rec::log_preamble_bytes + body;
  if (!seal(b, 0, at)) return;
  at += 4;
  while (b.size() - at >= rec::chunk_header_bytes) {
    const std::size_t payload = get_u32(b.data() + at + 16);
    if (payload > b.size()) return;
    const std::size_t end = at + rec::chunk_header_bytes + payload;
    if (!seal(b, at, end)) return;
    at = end + 4;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  fix_checksums(bytes);
  const fs::path log_file = cadmus::fuzz::scratch_file("in.cadlog", bytes.data(), bytes.size());
  try {
    const rec::LogReader log(log_file);
    require(log.valid_bytes() + log.ignored_bytes() == size, "bytes neither valid nor ignored");
    require(log.records().size() == log.record_count() * log.record_size(), "records not whole");
    const auto plan = rec::plan_export(log, {});
    require(plan.rows.size() == log.record_count(), "a record left out of the default plan");
    const auto texts = rec::event_texts(log);
    require(texts.size() == log.events().size(), "an event without its text");
    for (const std::size_t position : plan.positions)
      require(rec::planned_column(log, plan, position).size() == plan.rows.size(), "a short column");
    const std::size_t rows = rec::export_csv(log, log_file.parent_path() / "out.csv", {});
    require(rows == log.record_count(), "the CSV export lost rows");
  } catch (const cadmus::Error&) {
    // A log that cannot be read, refused with its offset: what the reader is for.
  }
  return 0;
}
