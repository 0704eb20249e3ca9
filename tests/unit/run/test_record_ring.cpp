// Full-ring accounting: a producer much faster than a throttled writer. The
// log goes into a pipe nobody reads until the producer is done, so the writer
// blocks and the ring fills; every refused push is counted, nothing blocks
// the producer, and what was accepted is exactly what the log holds.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include "cadmus/record/log_reader.hpp"
#include "cadmus/record/log_recorder.hpp"
#include "test_record_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cadmus::record;
using namespace cadmus::record::test;

constexpr std::size_t columns = 4;  // 40-byte records

// Copies the pipe into `out` until the writer closes it; bounded by `limit`.
void drain(int fd, const fs::path& out, std::chrono::seconds limit) {
  std::ofstream file(out, std::ios::binary);
  char buffer[65536];
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n <= 0) return;  // end of file: the recorder closed its side
    file.write(buffer, n);
  }
}

TEST(RecordRing, AFullRingCountsEveryRefusedPushAndBlocksNothing) {
  ScratchDir dir;
  const fs::path fifo = dir / "throttled.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  ASSERT_GE(reader, 0);

  LogRecorderOptions o;
  o.capacity = 64;
  o.max_chunk_bytes = 40 * 256;
  const std::uint64_t pushes = 200000;
  LogRecorder recorder(fifo, layout_with(columns), {}, o);
  std::vector<std::uint64_t> accepted;
  accepted.reserve(pushes);
  std::uint64_t refused = 0;
  for (std::uint64_t k = 0; k < pushes; ++k) {
    if (recorder.push(awkward_record(k, columns))) {
      accepted.push_back(k);
    } else {
      ++refused;
    }
  }
  // While nothing reads the pipe, the writer can hold at most a pipe buffer,
  // one chunk being written and the ring: far fewer than were pushed.
  const std::uint64_t pipe_bytes = static_cast<std::uint64_t>(::fcntl(reader, F_GETPIPE_SZ));
  const std::uint64_t bound = pipe_bytes / 40 + 256 + 64 + 256;
  EXPECT_LE(accepted.size(), bound);
  EXPECT_EQ(recorder.lost(), refused);

  std::thread consumer(drain, reader, dir / "copy.log", std::chrono::seconds(30));
  recorder.close();
  consumer.join();
  ::close(reader);

  EXPECT_FALSE(recorder.failed()) << recorder.failure();
  EXPECT_EQ(recorder.lost(), refused);
  EXPECT_EQ(recorder.written(), accepted.size());
  EXPECT_EQ(recorder.written() + recorder.lost(), pushes);

  const LogReader log(dir / "copy.log");
  EXPECT_TRUE(log.complete()) << log.tail_problem();
  ASSERT_EQ(log.record_count(), accepted.size());
  for (std::size_t i = 0; i < accepted.size(); ++i) {
    ASSERT_TRUE(same_bits(log.record(i)[0], step_time(accepted[i])));
    for (std::size_t c = 0; c < columns; ++c)
      ASSERT_TRUE(same_bits(log.record(i)[c + 1], awkward(accepted[i], c)));
  }
  ASSERT_TRUE(log.end().has_value());
  EXPECT_EQ(log.end()->records_lost, refused);
  EXPECT_EQ(log.end()->records_written, accepted.size());
}

}  // namespace
