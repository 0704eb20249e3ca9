#include "csv_recorder.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "cadmus/error.hpp"

namespace cadmus::run {

CsvRecorder::CsvRecorder(const std::filesystem::path& file, std::vector<std::string> headers,
                         std::vector<std::string> event_texts, std::size_t capacity)
    : path_(file), event_texts_(std::move(event_texts)), ring_(capacity, headers.size() + 1) {
  file_ = std::fopen(file.c_str(), "w");
  if (!file_) {
    throw Error(ErrorCode::invalid_argument, "cannot write recording '" + file.string() +
                                                 "': " + std::strerror(errno));
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  for (std::size_t i = 0; i < headers.size(); ++i) fmt::print(file_, "{}{}", i ? "," : "", headers[i]);
  std::fputs(",event\n", file_);
  thread_ = std::thread([this] { drain_loop(); });
}

CsvRecorder::~CsvRecorder() { close(); }

void CsvRecorder::close() {
  if (thread_.joinable()) {
    stop_.store(true);
    thread_.join();
  }
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
}

void CsvRecorder::write_record(std::span<const double> record) {
  const std::size_t n = record.size() - 1;
  // Time is k h: ten significant digits show it as the decimal it stands for
  // (1.001, not 1.0010000000000001); every other value is written in full.
  fmt::print(file_, "{:.10g}", record[0]);
  for (std::size_t i = 1; i < n; ++i) fmt::print(file_, ",{}", record[i]);
  const double event = record[n];
  if (event >= 0 && static_cast<std::size_t>(event) < event_texts_.size()) {
    fmt::print(file_, ",\"{}\"\n", event_texts_[static_cast<std::size_t>(event)]);
  } else {
    std::fputs(",\n", file_);
  }
  written_.fetch_add(1, std::memory_order_relaxed);
}

void CsvRecorder::drain_loop() {
  std::vector<double> record(ring_.record_size());
  auto last_flush = std::chrono::steady_clock::now();
  for (;;) {
    const bool stopping = stop_.load();
    bool any = false;
    while (ring_.pop(record)) {
      write_record(record);
      any = true;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_flush > std::chrono::milliseconds(100)) {
      std::fflush(file_);
      last_flush = now;
    }
    if (stopping) break;  // the ring was drained after stop was seen
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::fflush(file_);
}

}  // namespace cadmus::run
