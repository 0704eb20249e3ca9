// Unpacking an FMU with libzip: names checked first, then each entry written
// below the private folder (mkdtemp, mode 0700).
#include "archive.hpp"

#include <zip.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <vector>

#include <fmt/core.h>

#include "cadmus/error.hpp"

namespace cadmus::fmi {
namespace fs = std::filesystem;

ExtractedFmu::~ExtractedFmu() {
  if (root_.empty()) return;
  std::error_code ec;
  fs::remove_all(root_, ec);  // a folder left behind in /tmp is no reason to fail
}

std::string unsafe_entry_reason(const std::string& name) {
  if (name.empty()) return "an entry without a name";
  if (name.front() == '/') return "an absolute path";
  if (name.find('\\') != std::string::npos) return "a backslash in its path";
  if (name.size() > 1 && name[1] == ':') return "a drive letter";
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    if (name.compare(start, end - start, "..") == 0 && end - start == 2) {
      return "a '..' component that leaves the extraction folder";
    }
    start = end + 1;
  }
  return "";
}

namespace {

struct ZipCloser {
  void operator()(zip_t* z) const noexcept { zip_discard(z); }
};
struct FileCloser {
  void operator()(zip_file_t* f) const noexcept { zip_fclose(f); }
};
using Zip = std::unique_ptr<zip_t, ZipCloser>;

Zip open_zip(const fs::path& fmu) {
  int code = 0;
  zip_t* z = zip_open(fmu.c_str(), ZIP_RDONLY, &code);
  if (z) return Zip(z);
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  const std::string why = zip_error_strerror(&error);
  zip_error_fini(&error);
  if (code == ZIP_ER_NOENT) throw Error(ErrorCode::file_not_found, fmu.string() + ": no such file");
  if (code == ZIP_ER_NOZIP || code == ZIP_ER_INCONS) {
    throw Error(ErrorCode::parse, fmu.string() + ": not an FMU: not a zip archive (" + why + ")");
  }
  throw Error(ErrorCode::io, fmu.string() + ": cannot open the archive: " + why);
}

fs::path private_folder() {
  std::string pattern = (fs::temp_directory_path() / "cadmus-fmu-XXXXXX").string();
  if (!mkdtemp(pattern.data())) {
    throw Error(ErrorCode::io, "cannot make a temporary folder for an FMU in " +
                                   fs::temp_directory_path().string());
  }
  return pattern;
}

std::string bytes_text(std::uint64_t n) { return fmt::format("{} bytes", n); }

// before: refused before anything was written (else the folder goes with the error).
[[noreturn]] void too_big(const fs::path& fmu, const std::string& name, const std::string& why, bool before) {
  throw Error(ErrorCode::validation, fmu.string() + ": archive entry '" + name + "' " + why +
                                         " (a zip bomb?); the FMU is refused" +
                                         (before ? "; nothing was extracted" : ""));
}

// The entry's declared uncompressed size, refused past the limit for one entry.
std::uint64_t declared_size(zip_t* z, zip_int64_t index, const std::string& name, const fs::path& fmu,
                            const ExtractLimits& limits) {
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(z, static_cast<zip_uint64_t>(index), 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE)) {
    throw Error(ErrorCode::parse, fmu.string() + ": archive entry '" + name + "' declares no size");
  }
  if (st.size > limits.entry_bytes) {
    too_big(fmu, name,
            "would unpack to " + bytes_text(st.size) + ", more than the limit of " + bytes_text(limits.entry_bytes) +
                " for one entry",
            true);
  }
  return st.size;
}

// Writes the entry, counting its bytes: more than it declared is refused
// (a header that lies about the size), whatever the stream says.
void write_entry(zip_t* z, zip_int64_t index, const std::string& name, std::uint64_t declared,
                 const fs::path& target, const fs::path& fmu) {
  std::unique_ptr<zip_file_t, FileCloser> in(zip_fopen_index(z, static_cast<zip_uint64_t>(index), 0));
  if (!in) throw Error(ErrorCode::io, fmu.string() + ": cannot read entry '" + name + "': " + zip_strerror(z));
  fs::create_directories(target.parent_path());
  std::ofstream out(target, std::ios::binary);
  std::vector<char> buffer(1 << 16);
  std::uint64_t written = 0;
  for (;;) {
    const zip_int64_t n = zip_fread(in.get(), buffer.data(), buffer.size());
    if (n < 0) {
      throw Error(ErrorCode::io, fmu.string() + ": entry '" + name + "' is damaged: " + zip_file_strerror(in.get()));
    }
    if (n == 0) break;
    written += static_cast<std::uint64_t>(n);
    if (written > declared) {
      too_big(fmu, name, "unpacks to more than the " + bytes_text(declared) + " its header declares", false);
    }
    out.write(buffer.data(), n);
  }
  if (!out) throw Error(ErrorCode::io, "cannot write " + target.string() + " from " + fmu.string());
}

}  // namespace

ExtractedFmu extract_fmu(const fs::path& fmu, const ExtractLimits& limits) {
  const Zip z = open_zip(fmu);
  const zip_int64_t count = zip_get_num_entries(z.get(), 0);
  std::vector<std::string> names;
  std::vector<std::uint64_t> sizes;
  std::uint64_t total = 0;
  for (zip_int64_t i = 0; i < count; ++i) {
    const char* raw = zip_get_name(z.get(), static_cast<zip_uint64_t>(i), 0);
    std::string name = raw ? raw : "";
    if (const auto why = unsafe_entry_reason(name); !why.empty()) {
      throw Error(ErrorCode::validation, fmu.string() + ": archive entry '" + name + "' has " + why +
                                             "; the FMU is refused and nothing was extracted");
    }
    sizes.push_back(declared_size(z.get(), i, name, fmu, limits));
    total += sizes.back();
    if (total > limits.total_bytes) {
      too_big(fmu, name,
              "brings the archive's unpacked size to " + bytes_text(total) + ", more than the limit of " +
                  bytes_text(limits.total_bytes) + " for an FMU",
              true);
    }
    names.push_back(std::move(name));
  }
  ExtractedFmu out(private_folder());
  for (zip_int64_t i = 0; i < count; ++i) {
    const auto& name = names[static_cast<std::size_t>(i)];
    if (name.back() == '/') {
      fs::create_directories(out.root() / name);
    } else {
      write_entry(z.get(), i, name, sizes[static_cast<std::size_t>(i)], out.root() / name, fmu);
    }
  }
  return out;
}

}  // namespace cadmus::fmi
