// One recording path: the files a recording to PATH makes, chosen by the
// extension; the live CSV, written by the log's own writer thread, is byte
// for byte what `cadmus export --format csv` makes of the log (values with
// every bit pattern, events of each kind, texts that need quoting, column
// selection and decimation); a .mat or .dat is exported when it finishes.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "cadmus/error.hpp"
#include "cadmus/record/csv_export.hpp"
#include "cadmus/record/dat_export.hpp"
#include "cadmus/record/log_reader.hpp"
#include "cadmus/record/recording.hpp"
#include "test_record_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cadmus::record;
using namespace cadmus::record::test;
using cadmus::run::EventKind;
using cadmus::run::EventRecord;

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RecordTarget, IsChosenByTheExtension) {
  const auto csv = RecordTarget::for_path("out/run.csv");
  EXPECT_EQ(csv.format, RecordFormat::csv);
  EXPECT_EQ(csv.log, "out/run.csv.cadlog");
  EXPECT_EQ(csv.csv, "out/run.csv");
  const auto mat = RecordTarget::for_path("run.mat");
  EXPECT_EQ(mat.format, RecordFormat::mat);
  EXPECT_EQ(mat.log, "run.mat.cadlog");
  EXPECT_EQ(mat.out, "run.mat");
  EXPECT_TRUE(mat.csv.empty());
  const auto dat = RecordTarget::for_path("out/run.dat");
  EXPECT_EQ(dat.format, RecordFormat::dat);
  EXPECT_EQ(dat.out, "out/run");
  const auto log = RecordTarget::for_path("run.cadlog");
  EXPECT_EQ(log.format, RecordFormat::log);
  EXPECT_EQ(log.log, "run.cadlog");
  EXPECT_TRUE(log.out.empty() && log.csv.empty());
  try {
    (void)RecordTarget::for_path("run.txt");
    ADD_FAILURE() << "accepted run.txt";
  } catch (const cadmus::Error& e) {
    EXPECT_STREQ(e.what(), "recording 'run.txt': the name must end in .csv, .mat, .dat or .cadlog");
  }
}

// Plant variables for naming the events' variables; the layout's scenario
// events hold texts that CSV must quote.
std::vector<cadmus::plant::VariableInfo> some_variables() {
  using cadmus::plant::Kind;
  using cadmus::plant::Type;
  return {{"omega", "rad/s", Kind::state, Type::f64, 1, -1e9, 1e9},
          {"taps", "", Kind::parameter, Type::f64, 4, -1e9, 1e9}};
}

cadmus::run::RecordLayout quoted_layout(std::size_t columns) {
  auto layout = layout_with(columns);
  layout.scenario_events = {"load step, then \"hold\"", "two\nlines", "plain"};
  return layout;
}

EventRecord event_at(std::int64_t step, EventKind kind, std::uint32_t index, double value) {
  EventRecord e;
  e.step = step;
  e.time_s = step_time(static_cast<std::uint64_t>(step));
  e.kind = kind;
  e.index = index;
  e.element = 2;
  e.register_id = 3;
  e.fault = 1;
  e.value = value;
  return e;
}

// Events of each kind, several before the same step, pushed before the
// record of the step they were applied before, as the executive does.
void record_run(Recording& recording, std::size_t columns, std::uint64_t records) {
  std::thread producer([&] {
    for (std::uint64_t k = 0; k < records; ++k) {
      const auto s = static_cast<std::int64_t>(k);
      if (k % 97 == 5) {
        for (int kind = 0; kind < 8; ++kind)
          recording.push_event(event_at(s - 1, static_cast<EventKind>(kind),
                                        static_cast<std::uint32_t>(k % 3), awkward(k, 50)));
      }
      while (!recording.ready()) std::this_thread::yield();
      EXPECT_TRUE(recording.push(awkward_record(k, columns)));
    }
  });
  producer.join();
  recording.close();
}

void expect_csv_equals_export(const RecordingOptions& options, const CsvFormat& format = {}) {
  ScratchDir dir;
  const std::size_t columns = 5;
  const std::uint64_t records = 5000;
  Recording recording(dir / "run.csv", quoted_layout(columns), some_variables(), options);
  record_run(recording, columns, records);
  const auto summary = recording.finish();
  EXPECT_TRUE(summary.failure.empty()) << summary.failure;
  EXPECT_EQ(summary.records_lost, 0u);
  EXPECT_EQ(summary.csv_rows, summary.records_written);
  EXPECT_EQ(summary.records_written, (records + options.every - 1) / options.every);
  const LogReader log(dir / "run.csv.cadlog");
  ASSERT_TRUE(log.complete());
  export_csv(log, dir / "exported.csv", {}, format);
  const std::string live = contents(dir / "run.csv");
  const std::string exported = contents(dir / "exported.csv");
  ASSERT_EQ(live.size(), exported.size());
  EXPECT_TRUE(live == exported) << "the live CSV and the export differ";
  // The texts that need it are quoted, and the events are there.
  EXPECT_NE(live.find(",\"load step, then \"\"hold\"\"; "), std::string::npos);
  EXPECT_NE(live.find(",\"two\nlines; "), std::string::npos);
  EXPECT_NE(live.find("set taps[2] = "), std::string::npos);
  EXPECT_NE(live.find("sensor register 3: bias "), std::string::npos);
  EXPECT_NE(live.find("; paused; resumed; stopped"), std::string::npos);
}

TEST(RecordLiveCsv, IsTheExportOfItsLogByteForByte) { expect_csv_equals_export({}); }

TEST(RecordLiveCsv, KeepsTheSameBytesWithChosenColumnsAndDecimation) {
  RecordingOptions o;
  o.variables = {"c3", "c1"};
  o.every = 3;
  o.max_chunk_bytes = 1024;  // many chunks, and CSV rows written after each
  expect_csv_equals_export(o);
}

TEST(RecordLiveCsv, HasTheEventColumnEvenWithoutEvents) {
  ScratchDir dir;
  {
    Recording recording(dir / "quiet.csv", layout_with(2));
    recording.push(awkward_record(0, 2));
  }
  export_csv(LogReader(dir / "quiet.csv.cadlog"), dir / "exported.csv", {});
  const std::string live = contents(dir / "quiet.csv");
  EXPECT_EQ(live.substr(0, live.find('\n')), "time_s,c0,c1,event");
  EXPECT_EQ(live, contents(dir / "exported.csv"));
}

TEST(RecordLiveCsv, AnUnwritableCsvIsNamedBeforeTheRunStarts) {
  ScratchDir dir;
  fs::create_directories(dir / "run.csv");  // a folder where the CSV should go
  try {
    Recording recording(dir / "run.csv", layout_with(2));
    ADD_FAILURE() << "accepted a folder as the CSV";
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write recording '" + (dir / "run.csv").string() + "'"),
              std::string::npos)
        << e.what();
  }
}

TEST(RecordFinish, ExportsAMatOrDatFromTheLog) {
  ScratchDir dir;
  const std::uint64_t records = 300;
  {
    Recording mat(dir / "run.mat", layout_with(2));
    record_run(mat, 2, records);
    const auto summary = mat.finish();
    EXPECT_TRUE(summary.failure.empty()) << summary.failure;
    ASSERT_EQ(summary.exported, std::vector<fs::path>{dir / "run.mat"});
    EXPECT_GT(fs::file_size(dir / "run.mat"), records * 3 * 8);
    EXPECT_NE(summary.describe().find("exported to " + (dir / "run.mat").string()), std::string::npos);
  }
  Recording dat(dir / "run.dat", layout_with(2));
  record_run(dat, 2, records);
  const auto summary = dat.finish();
  EXPECT_TRUE(summary.failure.empty()) << summary.failure;
  ASSERT_EQ(summary.exported.size(), 3u);
  const std::string time = contents(dir / "run_time_s.dat");
  ASSERT_EQ(time.size(), records * 4);
  for (std::uint64_t k = 0; k < records; ++k) {
    float t;
    std::memcpy(&t, time.data() + 4 * k, 4);  // little-endian, as the machine
    EXPECT_EQ(t, to_float32(step_time(k))) << "record " << k;
  }
  EXPECT_FALSE(fs::exists(dir / "run.csv"));
}

TEST(RecordFinish, AFailedExportIsInTheSummary) {
  ScratchDir dir;
  fs::create_directories(dir / "run.mat");  // a folder where the .mat should go
  Recording recording(dir / "run.mat", layout_with(2));
  recording.push(awkward_record(0, 2));
  const auto summary = recording.finish();
  EXPECT_NE(summary.failure.find("cannot write MAT export"), std::string::npos) << summary.failure;
  EXPECT_NE(summary.describe().find("  recording failed: "), std::string::npos);
  EXPECT_EQ(summary.records_written, 1u);
}

}  // namespace
