#include "live_csv.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "cadmus/error.hpp"

namespace cadmus::record::detail {

namespace {

bool write_all(int fd, const char* data, std::size_t size) noexcept {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

LiveCsv::LiveCsv(const std::filesystem::path& file, const run::RecordLayout& layout,
                 std::vector<plant::VariableInfo> variables)
    : path_(file), events_(layout, std::move(variables)) {
  std::vector<std::string> names{"time_s"};
  for (const auto& c : layout.columns) names.push_back(c.name);
  for (std::size_t i = 0; i < names.size(); ++i) positions_.push_back(i);
  append_csv_header(text_, names, {});
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0 || !write_all(fd_, text_.data(), text_.size())) {
    const int error = errno;
    if (fd_ >= 0) ::close(fd_);
    throw Error(ErrorCode::io,
                "cannot write recording '" + file.string() + "': " + std::strerror(error));
  }
  text_.clear();
}

LiveCsv::~LiveCsv() { close(); }

// The writer thread may allocate; running out of memory ends the CSV, not the log.
void LiveCsv::add_event(const run::EventRecord& event) noexcept {
  if (failed()) return;
  try {
    events_.add(event);
  } catch (...) {
    fail("keeping an event", ENOMEM);
  }
}

void LiveCsv::add_row(std::span<const double> record) noexcept {
  if (failed()) return;
  try {
    append_csv_row(text_, record, positions_, events_.take(record[0]), {});
    ++pending_rows_;
  } catch (...) {
    fail("formatting a row", ENOMEM);
  }
}

void LiveCsv::commit() noexcept {
  if (failed() || pending_rows_ == 0) return;
  if (!write_all(fd_, text_.data(), text_.size())) {
    fail("writing", errno);
    return;
  }
  rows_.fetch_add(pending_rows_, std::memory_order_relaxed);
  discard();
}

void LiveCsv::discard() noexcept {
  text_.clear();
  pending_rows_ = 0;
}

void LiveCsv::close() noexcept {
  if (fd_ < 0) return;
  if (::close(fd_) != 0 && !failed()) fail("closing", errno);
  fd_ = -1;
}

void LiveCsv::fail(const char* what, int error_number) noexcept {
  if (failed()) return;
  try {
    failure_ = "cannot write recording '" + path_.string() + "': " + std::strerror(error_number) +
               " (" + what + " after " + std::to_string(rows()) + " rows)";
  } catch (...) {
  }
  discard();
  failed_.store(true, std::memory_order_release);
}

}  // namespace cadmus::record::detail
