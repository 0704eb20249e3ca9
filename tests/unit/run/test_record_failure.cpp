// A recording that cannot be written: a missing folder or a full device
// refuse the recorder at construction, naming the path; a disk that fills up
// mid-run (here a file size limit, which fails writes the same way) is
// reported, stops the writer cleanly and keeps every chunk written before.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <thread>

#include "cadmus/error.hpp"
#include "cadmus/record/log_reader.hpp"
#include "cadmus/record/log_recorder.hpp"
#include "test_record_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cadmus::record;
using namespace cadmus::record::test;

constexpr std::size_t columns = 3;

std::string construction_error(const fs::path& file) {
  try {
    LogRecorder recorder(file, layout_with(columns));
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::io);
    return e.what();
  }
  return "constructed";
}

TEST(RecordFailure, AMissingFolderIsRefusedNamingThePath) {
  ScratchDir dir;
  const fs::path file = dir / "no/such/folder/run.log";
  EXPECT_EQ(construction_error(file),
            "cannot write recording '" + file.string() + "': No such file or directory");
}

TEST(RecordFailure, AFullDeviceIsRefusedNamingThePath) {
  ASSERT_TRUE(fs::exists("/dev/full"));
  EXPECT_EQ(construction_error("/dev/full"),
            "cannot write recording '/dev/full': No space left on device (writing its header)");
}

struct ChildReport {
  int failed = 0;
  std::uint64_t pushed = 0, written = 0, lost = 0, refused_after = 0;
  char failure[256] = {};
};

// The child: limited to `limit` bytes per file, it records until the writer
// fails, then keeps pushing (refused, counted), closes and reports.
[[noreturn]] void record_into_a_filling_disk(const fs::path& file, rlim_t limit, int report_fd) {
  ::signal(SIGXFSZ, SIG_IGN);  // then a write past the limit fails with EFBIG
  const rlimit r{limit, limit};
  ::setrlimit(RLIMIT_FSIZE, &r);
  ChildReport report;
  {
    LogRecorderOptions o;
    o.max_chunk_bytes = 1024;
    o.flush_interval = std::chrono::milliseconds(5);
    LogRecorder recorder(file, layout_with(columns), {}, o);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    for (std::uint64_t k = 0; std::chrono::steady_clock::now() < give_up; ++k) {
      ++report.pushed;
      if (!recorder.push(awkward_record(k, columns)) && recorder.failed()) ++report.refused_after;
      if (report.refused_after >= 100) break;
      if (k % 16 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    recorder.close();
    report.failed = recorder.failed();
    report.written = recorder.written();
    report.lost = recorder.lost();
    std::strncpy(report.failure, recorder.failure().c_str(), sizeof report.failure - 1);
  }
  (void)!::write(report_fd, &report, sizeof report);
  ::_exit(0);
}

TEST(RecordFailure, ADiskFillingUpMidRunIsReportedAndKeepsWhatWasWritten) {
  ScratchDir dir;
  const fs::path file = dir / "filling.log";
  const rlim_t limit = 20000;  // the header and about 18 chunks of 1 KiB, then a partial one
  int pipe_fds[2];
  ASSERT_EQ(::pipe2(pipe_fds, O_CLOEXEC), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipe_fds[0]);
    record_into_a_filling_disk(file, limit, pipe_fds[1]);
  }
  ::close(pipe_fds[1]);
  ChildReport report;
  pollfd p{pipe_fds[0], POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 30000), 1) << "the child did not report within 30 s";
  ASSERT_EQ(::read(pipe_fds[0], &report, sizeof report), static_cast<ssize_t>(sizeof report));
  ::close(pipe_fds[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);

  EXPECT_TRUE(report.failed);
  EXPECT_EQ(
      std::string(report.failure)
          .rfind("cannot write recording '" + file.string() + "': File too large (writing after ",
                 0),
      0u)
      << report.failure;
  EXPECT_EQ(report.refused_after, 100u);
  EXPECT_EQ(report.written + report.lost, report.pushed);

  // Every chunk written before the failure reads back; the partial one is the tail.
  EXPECT_EQ(fs::file_size(file), limit);
  const LogReader log(file);
  EXPECT_FALSE(log.end().has_value());
  EXPECT_EQ(log.record_count(), report.written);
  EXPECT_GT(log.ignored_bytes(), 0u);
  EXPECT_NE(log.tail_problem().find("truncated"), std::string::npos) << log.tail_problem();
  for (std::size_t k = 0; k < log.record_count(); ++k)
    for (std::size_t c = 0; c < columns; ++c)
      ASSERT_TRUE(same_bits(log.record(k)[c + 1], awkward(k, c)));
}

}  // namespace
