// An FMU archive unpacked into a private temporary folder, removed again when
// the owner goes. Every entry's name is checked before anything is written, so
// an archive with one entry that leaves the folder (../, an absolute path) is
// refused whole and nothing of it is extracted (FMI 2.0 section 1.3 and
// FMI 3.0 section 2.5: an FMU is a zip file with paths relative to its root).
// The sizes are bounded too (a zip bomb would fill the disk): every entry's
// declared uncompressed size is checked before anything is written, and the
// bytes are counted while they are, against the declared size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>

namespace cadmus::fmi {

class ExtractedFmu {
 public:
  ExtractedFmu() = default;
  explicit ExtractedFmu(std::filesystem::path root) : root_(std::move(root)) {}
  ExtractedFmu(ExtractedFmu&& other) noexcept : root_(std::exchange(other.root_, {})) {}
  ExtractedFmu& operator=(ExtractedFmu&& other) noexcept {
    std::swap(root_, other.root_);  // the other's destructor removes what this held
    return *this;
  }
  ExtractedFmu(const ExtractedFmu&) = delete;
  ~ExtractedFmu();
  [[nodiscard]] const std::filesystem::path& root() const noexcept { return root_; }

 private:
  std::filesystem::path root_;
};

// Why an entry name may not be extracted, or "" when it may: absolute, a ".."
// component, a backslash (a Windows separator that another tool could follow),
// or empty.
std::string unsafe_entry_reason(const std::string& name);

// How much an FMU may unpack to (docs/fmi.md "Log and errors"): generous for
// binaries and resource tables, far below a full disk.
struct ExtractLimits {
  std::uint64_t entry_bytes = std::uint64_t{1} << 30;  // 1 GiB for one entry
  std::uint64_t total_bytes = std::uint64_t{2} << 30;  // 2 GiB for the whole archive
};

// Throws cadmus::Error naming the file: not a zip archive (parse), an unsafe
// entry or one past the limits (validation, naming the entry), a read or write
// failure (io).
ExtractedFmu extract_fmu(const std::filesystem::path& fmu, const ExtractLimits& limits = {});

}  // namespace cadmus::fmi
