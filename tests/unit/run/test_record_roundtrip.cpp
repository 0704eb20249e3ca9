// The binary log written through the sink from a producer thread and read
// back: every bit of every value, the events, the header and the end marker's
// counts; column selection and decimation; the options it refuses.
#include <gtest/gtest.h>

#include <string_view>
#include <thread>

#include "cadmus/error.hpp"
#include "cadmus/record/log_format.hpp"
#include "cadmus/record/log_reader.hpp"
#include "cadmus/record/log_recorder.hpp"
#include "test_record_support.hpp"

namespace {

using namespace cadmus::record;
using namespace cadmus::record::test;
using cadmus::run::EventKind;
using cadmus::run::EventRecord;

TEST(RecordCrc32, MatchesTheStandardCheckValue) {
  constexpr std::string_view check = "123456789";
  const auto* bytes = reinterpret_cast<const unsigned char*>(check.data());
  EXPECT_EQ(crc32({bytes, check.size()}), 0xCBF43926u);
  // Continuing over a split gives the CRC of the whole.
  EXPECT_EQ(crc32({bytes + 4, 5}, crc32({bytes, 4})), 0xCBF43926u);
}

std::vector<EventRecord> some_events() {
  std::vector<EventRecord> events;
  for (int i = 0; i < 300; ++i) {
    EventRecord e;
    e.step = 7 * i;
    e.time_s = step_time(7 * static_cast<std::uint64_t>(i));
    e.kind = static_cast<EventKind>(i % 8);
    e.index = static_cast<std::uint32_t>(i % 3);
    e.element = static_cast<std::uint32_t>(i % 5);
    e.register_id = i % 2 ? -1 : i;
    e.fault = -i;
    e.value = awkward(static_cast<std::uint64_t>(i), 99);
    events.push_back(e);
  }
  return events;
}

void expect_same_event(const EventRecord& a, const EventRecord& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(same_bits(a.time_s, b.time_s));
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.element, b.element);
  EXPECT_EQ(a.register_id, b.register_id);
  EXPECT_EQ(a.fault, b.fault);
  EXPECT_TRUE(same_bits(a.value, b.value));
}

TEST(RecordRoundTrip, ProducerThreadToReaderBitExact) {
  ScratchDir dir;
  const std::size_t columns = 7;
  const std::uint64_t records = 20000;
  const auto layout = layout_with(columns);
  std::vector<cadmus::plant::VariableInfo> variables{
      {"omega", "rad/s", cadmus::plant::Kind::state, cadmus::plant::Type::f64, 1, -1e300, 1e300},
      {"taps", "", cadmus::plant::Kind::parameter, cadmus::plant::Type::u16, 4, 0, 65535}};
  LogRecorderOptions options;
  options.capacity = 1 << 15;      // holds the whole run: nothing may be lost
  options.max_chunk_bytes = 4096;  // many chunks
  options.flush_interval = std::chrono::milliseconds(5);
  const auto events = some_events();
  std::uint64_t refused = 0;
  {
    LogRecorder recorder(dir / "run.log", layout, variables, options);
    std::thread producer([&] {
      for (std::uint64_t k = 0; k < records; ++k) {
        refused += !recorder.push(awkward_record(k, columns));
        if (k % 64 == 0 && k / 64 < events.size()) refused += !recorder.push_event(events[k / 64]);
      }
    });
    producer.join();
    recorder.close();
    EXPECT_EQ(refused, 0u);
    EXPECT_EQ(recorder.written(), records);
    EXPECT_EQ(recorder.lost(), 0u);
    EXPECT_EQ(recorder.written_events(), events.size());
    EXPECT_FALSE(recorder.failed()) << recorder.failure();
  }
  const LogReader log(dir / "run.log");
  EXPECT_TRUE(log.complete()) << log.tail_problem();
  EXPECT_EQ(log.ignored_bytes(), 0u);
  EXPECT_GT(log.chunk_count(), records * (columns + 1) * 8 / 4096);
  const auto& h = log.header();
  EXPECT_EQ(h.version, 1);
  EXPECT_EQ(h.layout.plant_name, layout.plant_name);
  EXPECT_EQ(h.layout.scenario_file, layout.scenario_file);
  EXPECT_EQ(h.layout.seed, layout.seed);
  EXPECT_EQ(h.layout.step_s, layout.step_s);
  EXPECT_EQ(h.layout.scenario_events, layout.scenario_events);
  EXPECT_EQ(h.record_every, 1u);
  EXPECT_GT(h.start_unix_ns, 1'600'000'000'000'000'000);  // after 2020
  ASSERT_EQ(h.layout.columns.size(), columns);
  for (std::size_t c = 0; c < columns; ++c) {
    EXPECT_EQ(h.layout.columns[c].name, layout.columns[c].name);
    EXPECT_EQ(h.layout.columns[c].unit, layout.columns[c].unit);
    EXPECT_EQ(h.layout.columns[c].kind, layout.columns[c].kind);
    EXPECT_EQ(h.layout.columns[c].type, layout.columns[c].type);
  }
  ASSERT_EQ(h.variables.size(), 2u);
  EXPECT_EQ(h.variables[1].name, "taps");
  EXPECT_EQ(h.variables[1].length, 4u);
  EXPECT_EQ(h.variables[1].type, cadmus::plant::Type::u16);
  EXPECT_EQ(h.variables[0].min, -1e300);
  ASSERT_EQ(log.record_count(), records);
  std::uint64_t mismatches = 0;
  for (std::uint64_t k = 0; k < records; ++k) {
    const auto expected = awkward_record(k, columns);
    for (std::size_t i = 0; i <= columns; ++i)
      mismatches += !same_bits(log.record(k)[i], expected[i]);
  }
  EXPECT_EQ(mismatches, 0u);
  ASSERT_EQ(log.events().size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) expect_same_event(log.events()[i], events[i]);
  ASSERT_TRUE(log.end().has_value());
  EXPECT_EQ(log.end()->records_written, records);
  EXPECT_EQ(log.end()->records_lost, 0u);
  EXPECT_EQ(log.end()->events_written, events.size());
  EXPECT_EQ(log.end()->events_lost, 0u);
  EXPECT_GE(log.end()->end_unix_ns, h.start_unix_ns);
}

TEST(RecordRoundTrip, KeepsChosenColumnsAndEveryNthRecord) {
  ScratchDir dir;
  auto layout = layout_with(3);
  layout.columns.push_back(
      {"taps[0]", "", cadmus::plant::Kind::parameter, cadmus::plant::Type::f64});
  layout.columns.push_back(
      {"taps[1]", "", cadmus::plant::Kind::parameter, cadmus::plant::Type::f64});
  LogRecorderOptions options;
  options.variables = {"taps", "c1"};  // an array by its base name, then a scalar
  options.every = 3;
  const std::uint64_t records = 1000;
  {
    LogRecorder recorder(dir / "some.log", layout, {}, options);
    ASSERT_EQ(recorder.layout().columns.size(), 3u);
    for (std::uint64_t k = 0; k < records; ++k) EXPECT_TRUE(recorder.push(awkward_record(k, 5)));
    recorder.close();
    EXPECT_EQ(recorder.written(), (records + 2) / 3);
  }
  const LogReader log(dir / "some.log");
  ASSERT_EQ(log.header().layout.columns.size(), 3u);
  EXPECT_EQ(log.header().layout.columns[0].name, "taps[0]");
  EXPECT_EQ(log.header().layout.columns[1].name, "taps[1]");
  EXPECT_EQ(log.header().layout.columns[2].name, "c1");
  EXPECT_EQ(log.header().layout.columns[2].unit, "rad/s");
  EXPECT_EQ(log.header().record_every, 3u);
  ASSERT_EQ(log.record_count(), (records + 2) / 3);
  for (std::size_t i = 0; i < log.record_count(); ++i) {
    const std::uint64_t k = 3 * i;
    EXPECT_TRUE(same_bits(log.record(i)[0], step_time(k)));
    EXPECT_TRUE(same_bits(log.record(i)[1], awkward(k, 3)));
    EXPECT_TRUE(same_bits(log.record(i)[2], awkward(k, 4)));
    EXPECT_TRUE(same_bits(log.record(i)[3], awkward(k, 1)));
  }
}

TEST(RecordRoundTrip, AnEmptyRunIsACompleteLog) {
  ScratchDir dir;
  { LogRecorder recorder(dir / "empty.log", layout_with(2)); }  // the destructor closes
  const LogReader log(dir / "empty.log");
  EXPECT_TRUE(log.complete());
  EXPECT_EQ(log.record_count(), 0u);
  EXPECT_EQ(log.chunk_count(), 1u);  // the end marker
}

TEST(RecordRoundTrip, WrongSizedRecordsAreRefusedAndCounted) {
  ScratchDir dir;
  LogRecorder recorder(dir / "sizes.log", layout_with(2));
  const std::vector<double> short_record{0.0, 1.0};
  EXPECT_FALSE(recorder.push(short_record));
  EXPECT_TRUE(recorder.push(awkward_record(0, 2)));
  recorder.close();
  EXPECT_EQ(recorder.lost(), 1u);
  EXPECT_EQ(recorder.written(), 1u);
}

void expect_refused(const LogRecorderOptions& options, const std::string& needle) {
  ScratchDir dir;
  try {
    LogRecorder recorder(dir / "x.log", layout_with(2), {}, options);
    FAIL() << "accepted options that should name " << needle;
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "x.log")) << "a refused recorder created its file";
}

TEST(RecordOptions, BadOptionsAreRefusedNamingThem) {
  LogRecorderOptions o;
  o.variables = {"c0", "nope"};
  expect_refused(o, "unknown variable 'nope' (recorded: c0, c1)");
  o = {};
  o.variables = {"c0", "c0"};
  expect_refused(o, "'c0' is asked for twice");
  o = {};
  o.every = 0;
  expect_refused(o, "every = 0");
  o = {};
  o.capacity = 0;
  expect_refused(o, "capacity = 0");
  o = {};
  o.flush_interval = std::chrono::milliseconds(0);
  expect_refused(o, "flush_interval = 0 ms");
  o = {};
  o.max_chunk_bytes = 100;
  expect_refused(o, "max_chunk_bytes = 100");
}

}  // namespace
