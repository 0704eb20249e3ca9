// An FMU's zip archive: any bytes. It is refused as a cadmus::Error naming the
// file, or extracted into its private folder with every file inside it; no
// other exception comes out, and the folder is gone when the owner goes.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "cadmus/error.hpp"
#include "fmi/archive.hpp"
#include "fuzz_support.hpp"
#include "scratch_file.hpp"

namespace fs = std::filesystem;
using cadmus::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = cadmus::fuzz::scratch_file("archive.fmu", data, size);
  fs::path root;
  try {
    const auto extracted = cadmus::fmi::extract_fmu(file);
    root = extracted.root();
    const std::string inside = fs::weakly_canonical(root).string() + "/";
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      require(fs::weakly_canonical(e.path()).string().starts_with(inside), "a file outside the folder");
      require(!e.is_symlink(), "a link extracted");
    }
  } catch (const cadmus::Error& e) {
    require(std::string_view(e.what()).find(file.string()) != std::string_view::npos,
            "a refusal that does not name the file");
  }
  if (!root.empty()) require(!fs::exists(root), "the folder left behind");
  return 0;
}
