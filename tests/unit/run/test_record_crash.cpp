// A recording process killed outright (SIGKILL, no close()): the log it
// leaves is readable up to its last written chunk, every value in it right,
// and the cut-off tail is measured instead of failing the read.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <thread>

#include "cadmus/record/log_reader.hpp"
#include "cadmus/record/log_recorder.hpp"
#include "test_record_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cadmus::record;
using namespace cadmus::record::test;

constexpr std::size_t columns = 5;

// The child: records until killed (or 60 s, so that it can never linger),
// telling the parent through the pipe how many records are in the file.
[[noreturn]] void record_until_killed(const fs::path& file, int report_fd) {
  LogRecorderOptions o;
  o.flush_interval = std::chrono::milliseconds(20);
  o.max_chunk_bytes = 4096;
  LogRecorder recorder(file, layout_with(columns), {}, o);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (std::uint64_t k = 0; std::chrono::steady_clock::now() < give_up; ++k) {
    recorder.push(awkward_record(k, columns));
    if (k % 100 == 0) {
      const std::uint64_t written = recorder.written();
      (void)!::write(report_fd, &written, sizeof written);  // non-blocking; a full pipe skips
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  ::_exit(3);
}

// The largest count the child reported before it died; reads for at most
// `limit`, and stops early once `enough` is reported.
std::uint64_t read_reports(int fd, std::uint64_t enough, std::chrono::milliseconds limit) {
  std::uint64_t latest = 0, value = 0;
  const auto end = std::chrono::steady_clock::now() + limit;
  while (latest < enough && std::chrono::steady_clock::now() < end) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const ssize_t n = ::read(fd, &value, sizeof value);
    if (n == static_cast<ssize_t>(sizeof value)) latest = std::max(latest, value);
    if (n == 0) break;  // the child is gone
  }
  return latest;
}

TEST(RecordCrash, SigkillLeavesTheLogReadableUpToItsLastWrittenChunk) {
  ScratchDir dir;
  const fs::path file = dir / "killed.log";
  int report[2];
  ASSERT_EQ(::pipe2(report, O_CLOEXEC), 0);
  ASSERT_EQ(::fcntl(report[1], F_SETFL, O_NONBLOCK), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(report[0]);
    record_until_killed(file, report[1]);
  }
  ::close(report[1]);
  // Several chunks in, then kill it mid-run.
  const std::uint64_t before_kill = read_reports(report[0], 3000, std::chrono::seconds(30));
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child ended by itself";
  // Reports still in the pipe were sent before the kill: each is a lower bound too.
  const std::uint64_t reported =
      std::max(before_kill, read_reports(report[0], UINT64_MAX, std::chrono::milliseconds(200)));
  ::close(report[0]);
  ASSERT_GE(reported, 3000u) << "the child did not get far enough within 30 s";

  const LogReader log(file);
  EXPECT_FALSE(log.end().has_value()) << "a killed recorder cannot have written its end marker";
  EXPECT_EQ(log.valid_bytes() + log.ignored_bytes(), fs::file_size(file));
  EXPECT_EQ(log.ignored_bytes() > 0, !log.tail_problem().empty()) << log.tail_problem();
  EXPECT_GE(log.record_count(), reported);
  // Records are k = 0, 1, 2, ... with no gap (the ring never filled at this
  // pace, but a gap would only be allowed, never a wrong value).
  std::int64_t previous = -1;
  std::uint64_t wrong = 0;
  for (std::size_t i = 0; i < log.record_count(); ++i) {
    const auto r = log.record(i);
    const auto k = static_cast<std::uint64_t>(std::llround(r[0] * 1e3));
    EXPECT_GT(static_cast<std::int64_t>(k), previous);
    previous = static_cast<std::int64_t>(k);
    wrong += !same_bits(r[0], step_time(k));
    for (std::size_t c = 0; c < columns; ++c) wrong += !same_bits(r[c + 1], awkward(k, c));
  }
  EXPECT_EQ(wrong, 0u);
}

}  // namespace
