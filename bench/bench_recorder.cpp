// The recording under a monitor's load, 32 channels at 10 kHz: a producer thread on absolute deadlines pushes into a
// record::Recording, and the writer thread's CPU share comes from
// /proc/self/task/<tid>/stat against wall time. `--recorder log` records to a
// .cadlog (the binary log alone); `--recorder csv`, the peer, to a .csv: the
// same thread then writes the log and the live CSV from the same records
// (BENCHMARKS.md "Recorder"). A measurement, not a test: it exits 0 when the
// run completes, whatever the figures, after checking that every written
// record reads back from the log and that the CSV has a row for each.
#include <dirent.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cadmus/record/log_reader.hpp"
#include "cadmus/record/recording.hpp"

namespace {

namespace fs = std::filesystem;

struct Options {
  double duration_s = 600.0;
  int channels = 32;
  double rate_hz = 10000.0;
  fs::path dir = fs::temp_directory_path();
  std::string recorder = "log";  // log, csv
  bool keep = false;
};

struct Result {
  std::uint64_t pushed = 0, written = 0, lost = 0, late = 0;
  double wall_s = 0, recorder_cpu_s = 0, producer_cpu_s = 0, max_late_us = 0;
  std::uint64_t bytes = 0, csv_bytes = 0;
  std::string check;
};

std::set<int> task_ids() {
  std::set<int> ids;
  if (DIR* d = opendir("/proc/self/task")) {
    while (const dirent* e = readdir(d))
      if (e->d_name[0] != '.') ids.insert(std::atoi(e->d_name));
    closedir(d);
  }
  return ids;
}

// utime + stime of one thread (fields 14 and 15 of its stat line), in seconds.
double thread_cpu_s(int tid) {
  std::ifstream in("/proc/self/task/" + std::to_string(tid) + "/stat");
  std::string line;
  std::getline(in, line);
  std::istringstream fields(line.substr(line.rfind(')') + 2));  // after "pid (comm) "
  std::string f;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14) utime = std::stoull(f);
    if (i == 15) stime = std::stoull(f);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double value(std::uint64_t k, int c) { return static_cast<double>(k) + 0.001 * c; }

timespec add_ns(timespec t, long ns) {
  t.tv_nsec += ns;
  while (t.tv_nsec >= 1'000'000'000) {
    t.tv_nsec -= 1'000'000'000;
    ++t.tv_sec;
  }
  return t;
}

double late_us(const timespec& deadline) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return (static_cast<double>(now.tv_sec - deadline.tv_sec) * 1e9 +
          static_cast<double>(now.tv_nsec - deadline.tv_nsec)) *
         1e-3;
}

// Pushes one record a period, each at its absolute deadline, so a late wake-up
// is followed by catching up rather than by a slower rate.
template <class Push>
void produce(const Options& o, Push push, Result& r) {
  const long period_ns = static_cast<long>(1e9 / o.rate_hz);
  const auto steps = static_cast<std::uint64_t>(o.duration_s * o.rate_hz);
  std::vector<double> record(static_cast<std::size_t>(o.channels) + 1);
  timespec deadline{};
  clock_gettime(CLOCK_MONOTONIC, &deadline);
  for (std::uint64_t k = 0; k < steps; ++k) {
    deadline = add_ns(deadline, period_ns);
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr);
    const double late = late_us(deadline);
    r.late += late > period_ns * 1e-3;
    r.max_late_us = std::max(r.max_late_us, late);
    record[0] = static_cast<double>(k) / o.rate_hz;
    for (int c = 0; c < o.channels; ++c) record[static_cast<std::size_t>(c) + 1] = value(k, c);
    r.lost += !push(record);
    ++r.pushed;
  }
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  r.producer_cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                     1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

cadmus::run::RecordLayout bench_layout(int channels) {
  cadmus::run::RecordLayout l;
  l.plant_name = "recorder benchmark";
  l.step_s = 1e-4;
  for (int c = 0; c < channels; ++c)
    l.columns.push_back(
        {"ch" + std::to_string(c), "V", cadmus::plant::Kind::output, cadmus::plant::Type::f64});
  return l;
}

Result measure(const Options& o, cadmus::run::RecordSink& recorder, int recorder_tid) {
  Result r;
  const auto start = std::chrono::steady_clock::now();
  std::thread producer([&] {
    produce(
        o, [&](const std::vector<double>& v) { return recorder.push(v); }, r);
  });
  producer.join();
  for (int i = 0; i < 10000 && recorder.written() + recorder.lost() < r.pushed; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.recorder_cpu_s = thread_cpu_s(recorder_tid);
  recorder.close();
  r.written = recorder.written();
  r.lost = recorder.lost();
  return r;
}

std::string check_log(const fs::path& file, const Result& r, int channels) {
  const cadmus::record::LogReader log(file);
  if (!log.complete()) return "incomplete: " + log.tail_problem();
  if (log.record_count() != r.written) return "record count differs from written()";
  std::uint64_t k = 0, bad = 0;
  for (std::size_t i = 0; i < log.record_count(); ++i, ++k) {
    const auto rec = log.record(i);
    for (int c = 0; c < channels; ++c) bad += rec[static_cast<std::size_t>(c) + 1] != value(k, c);
  }
  return bad == 0 ? "every value read back" : std::to_string(bad) + " values differ";
}

// The recorder's thread is the one task that appeared while it was constructed.
int new_task(const std::set<int>& before) {
  for (const int id : task_ids())
    if (!before.count(id)) return id;
  return -1;
}

std::uint64_t lines_in(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

Result run(const Options& o) {
  const fs::path path = o.dir / (o.recorder == "csv" ? "bench_recorder.csv" : "bench_recorder.cadlog");
  const auto before = task_ids();
  cadmus::record::Recording recording(path, bench_layout(o.channels));
  Result r = measure(o, recording, new_task(before));
  const auto target = recording.target();
  r.check = check_log(target.log, r, o.channels);
  r.bytes = fs::file_size(target.log);
  if (!target.csv.empty()) {
    r.csv_bytes = fs::file_size(target.csv);
    const std::uint64_t rows = lines_in(target.csv) - 1;
    r.check += rows == r.written ? "; a CSV row for each" : "; CSV rows differ: " + std::to_string(rows);
  }
  if (!o.keep) {
    fs::remove(target.log);
    if (!target.csv.empty()) fs::remove(target.csv);
  }
  return r;
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--duration")
      o.duration_s = std::stod(v);
    else if (a == "--channels")
      o.channels = std::stoi(v);
    else if (a == "--rate")
      o.rate_hz = std::stod(v);
    else if (a == "--dir")
      o.dir = v;
    else if (a == "--recorder" && (v == "log" || v == "csv"))
      o.recorder = v;
    else if (a == "--keep")
      o.keep = v == "1";
    else
      return false;
  }
  return argc % 2 == 1 && o.duration_s > 0 && o.channels > 0 && o.rate_hz > 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: %s [--duration S] [--channels N] [--rate HZ] [--dir DIR]\n"
                 "          [--recorder log|csv] [--keep 0|1]\n"
                 "  defaults: --duration 600 --channels 32 --rate 10000 --recorder log\n",
                 argv[0]);
    return 2;
  }
  const Result r = run(o);
  std::printf(
      "{\"recorder\": \"%s\", \"channels\": %d, \"rate_hz\": %.0f, \"duration_s\": %.1f,\n"
      " \"pushed\": %llu, \"written\": %llu, \"lost\": %llu, \"bytes\": %llu, \"csv_bytes\": %llu,\n"
      " \"wall_s\": %.2f, \"recorder_cpu_s\": %.2f, \"recorder_cpu_share\": %.4f,\n"
      " \"producer_cpu_s\": %.2f, \"late_wakeups\": %llu, \"max_late_us\": %.0f,\n"
      " \"check\": \"%s\"}\n",
      o.recorder.c_str(), o.channels, o.rate_hz, o.duration_s,
      static_cast<unsigned long long>(r.pushed), static_cast<unsigned long long>(r.written),
      static_cast<unsigned long long>(r.lost), static_cast<unsigned long long>(r.bytes),
      static_cast<unsigned long long>(r.csv_bytes), r.wall_s,
      r.recorder_cpu_s, r.recorder_cpu_s / r.wall_s, r.producer_cpu_s,
      static_cast<unsigned long long>(r.late), r.max_late_us, r.check.c_str());
  return 0;
}
