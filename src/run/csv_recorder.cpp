#include "csv_recorder.hpp"

#include <fmt/core.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

#include "cadmus/error.hpp"

namespace cadmus::run {

CsvRecorder::CsvRecorder(const std::filesystem::path& file, RecordLayout layout,
                         std::vector<plant::VariableInfo> variables, std::size_t capacity)
    : path_(file), layout_(std::move(layout)), variables_(std::move(variables)),
      ring_(capacity, layout_.columns.size() + 1) {
  file_ = std::fopen(file.c_str(), "w");
  if (!file_) {
    throw Error(ErrorCode::invalid_argument, "cannot write recording '" + file.string() +
                                                 "': " + std::strerror(errno));
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  std::fputs("time_s", file_);
  for (const auto& c : layout_.columns) fmt::print(file_, ",{}", c.name);
  std::fputs(",event\n", file_);
  thread_ = std::thread([this] { drain_loop(); });
}

CsvRecorder::~CsvRecorder() { close(); }

bool CsvRecorder::push_event(const EventRecord& event) noexcept {
  if (events_.push(event)) return true;
  lost_events_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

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

// A row ends step k = t / h; an event applied before step s belongs to the
// first row whose step is s + 1 or later (later when rows are decimated).
void CsvRecorder::write_record(std::span<const double> record) {
  // Time is k h: ten significant digits show it as the decimal it stands for
  // (1.001, not 1.0010000000000001); every other value is written in full.
  fmt::print(file_, "{:.10g}", record[0]);
  for (std::size_t i = 1; i < record.size(); ++i) fmt::print(file_, ",{}", record[i]);
  const auto row_step = static_cast<std::int64_t>(std::llround(record[0] / layout_.step_s));
  std::string text;
  std::size_t kept = 0;
  for (const auto& e : pending_events_) {
    if (e.step + 1 <= row_step) {
      text += (text.empty() ? "" : "; ") + describe(e, layout_, variables_);
    } else {
      pending_events_[kept++] = e;
    }
  }
  pending_events_.resize(kept);
  for (auto& c : text) {
    if (c == '"') c = '\'';  // the cell is quoted: keep it one cell
  }
  if (text.empty()) {
    std::fputs(",\n", file_);
  } else {
    fmt::print(file_, ",\"{}\"\n", text);
  }
  written_.fetch_add(1, std::memory_order_relaxed);
}

void CsvRecorder::drain_loop() {
  std::vector<double> record(layout_.columns.size() + 1);
  auto last_flush = std::chrono::steady_clock::now();
  for (;;) {
    const bool stopping = stop_.load();
    bool any = false;
    for (EventRecord e; events_.pop(e);) pending_events_.push_back(e);
    while (ring_.pop(record)) {
      for (EventRecord e; events_.pop(e);) pending_events_.push_back(e);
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
