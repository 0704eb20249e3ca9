#include "build_plant.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cadmus/error.hpp"
#include "common/find_program.hpp"
#include "compiler_output.hpp"
#include "generate_plant.hpp"

extern char** environ;

namespace cadmus::plantdef {
namespace fs = std::filesystem;
namespace {

// FNV-1a, 64 bit: a stable hash (std::hash is not stable across builds).
class Fnv1a {
 public:
  void add(std::string_view s) {
    for (unsigned char c : s) {
      h_ ^= c;
      h_ *= 0x100000001b3ULL;
    }
    h_ ^= 0xff;  // separator, so that ("ab", "c") and ("a", "bc") differ
    h_ *= 0x100000001b3ULL;
  }
  [[nodiscard]] std::string hex() const {
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h_));
    return buffer;
  }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The compiler as a path: searched on PATH when it has no slash.
fs::path find_compiler(const std::string& compiler) {
  if (auto found = common::find_program(compiler)) return *found;
  throw Error(ErrorCode::compile,
              "C++ compiler '" + compiler +
                  "' not found: install g++ (apt-get install g++) or set CXX to a C++20 compiler");
}

// Everything the shared object depends on goes into its key.
// What a plant links the model library from: the shared one, or the archive of the
// same objects whose symbols the link hides (BuildOptions::self_contained).
const char* core_library(const BuildOptions& options) {
  return options.self_contained ? "libcadmus_core_embed.a" : "libcadmus_core.so";
}

std::string cache_key(const std::string& source, const fs::path& compiler,
                      const BuildOptions& options) {
  Fnv1a h;
  h.add(source);
  h.add(compiler.string());
  std::error_code ec;
  h.add(std::to_string(fs::file_size(compiler, ec)));
  h.add(std::to_string(fs::last_write_time(compiler, ec).time_since_epoch().count()));
  for (const auto& f : options.flags) h.add(f);
  const fs::path library = options.library_dir / core_library(options);
  h.add(library.string());
  h.add(std::to_string(fs::file_size(library, ec)));
  h.add(std::to_string(fs::last_write_time(library, ec).time_since_epoch().count()));
  std::vector<fs::path> headers;
  for (const auto& entry : fs::recursive_directory_iterator(options.include_dir, ec)) {
    if (entry.is_regular_file()) headers.push_back(entry.path());
  }
  std::sort(headers.begin(), headers.end());
  for (const auto& header : headers) {
    h.add(header.string());
    h.add(read_file(header));
  }
  return h.hex();
}

// Runs the compiler with its output captured in `log`; returns its exit status.
int run_compiler(const fs::path& compiler, const std::vector<std::string>& args,
                 const fs::path& log) {
  std::vector<char*> argv;
  std::string program = compiler.string();
  argv.push_back(program.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw Error(ErrorCode::compile, "cannot start C++ compiler '" + program + "'");
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

fs::path default_cache_dir() {
  if (const char* c = std::getenv("CADMUS_CACHE_DIR"); c && *c) return c;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "cadmus";
  if (const char* home = std::getenv("HOME"); home && *home) {
    return fs::path(home) / ".cache" / "cadmus";
  }
  return fs::temp_directory_path() / "cadmus-cache";
}

void report(const BuildResult& result, const BuildOptions& options) {
  if (!result.warnings.empty() && options.report_warnings) options.report_warnings(result.warnings);
}

}  // namespace

BuildOptions default_build_options() {
  BuildOptions o;
  o.cache_dir = default_cache_dir();
  const char* cxx = std::getenv("CXX");
  o.compiler = cxx && *cxx ? cxx : "c++";
  o.flags = {"-std=c++20", "-O3", "-fPIC", "-shared", "-fvisibility=hidden", "-Wall", "-Wextra"};
  o.report_warnings = [](const std::string& warnings) { std::fputs(warnings.c_str(), stderr); };
  const char* inc = std::getenv("CADMUS_INCLUDE_DIR");
  o.include_dir = inc && *inc ? fs::path(inc) : fs::path(CADMUS_INCLUDE_DIR);
  const char* lib = std::getenv("CADMUS_LIBRARY_DIR");
  o.library_dir = lib && *lib ? fs::path(lib) : fs::path(CADMUS_LIBRARY_DIR);
  return o;
}

BuildResult build_plant(const PlantSpec& spec, const BuildOptions& options) {
  const fs::path compiler = find_compiler(options.compiler);
  // The key is taken over source generated for a fixed file name, so that it
  // does not depend on where the cache is.
  const std::string source = generate_plant(spec, "plant.cpp");
  const std::string key = cache_key(source, compiler, options);
  const fs::path entry = options.cache_dir / (spec.name + "-" + key);
  BuildResult result{entry / "plant.so", entry / "plant.cpp", true, ""};
  if (fs::exists(result.shared_object)) {
    result.warnings = read_file(entry / "warnings.txt");
    report(result, options);
    return result;
  }

  fs::create_directories(options.cache_dir);
  const fs::path work = options.cache_dir / ("tmp-" + key + "-" + std::to_string(getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  std::ofstream(work / "plant.cpp") << generate_plant(spec, (entry / "plant.cpp").string());

  std::vector<std::string> args = options.flags;
  args.push_back("-I" + options.include_dir.string());
  args.insert(args.end(), {"-o", (work / "plant.so").string(), (work / "plant.cpp").string()});
  const std::string libdir = options.library_dir.string();
  if (options.self_contained) {
    // --exclude-libs: the archive's symbols stay inside the plant, bound to its own
    // copy even where the loading program has the same names.
    args.insert(args.end(), {(options.library_dir / core_library(options)).string(), "-Wl,--exclude-libs,ALL", "-lfmt"});
  } else {
    args.insert(args.end(), {"-L" + libdir, "-Wl,-rpath," + libdir, "-lcadmus_core"});
  }
  const int status = run_compiler(compiler, args, work / "build.log");
  if (status != 0) {
    const std::string log = read_file(work / "build.log");
    fs::remove_all(work);
    throw Error(ErrorCode::compile,
                "compiling plant '" + spec.name + "' failed (" + compiler.string() +
                    " exited with " + std::to_string(status) + "):\n" + user_diagnostics(log));
  }
  result.warnings = user_diagnostics(read_file(work / "build.log"));
  std::ofstream(work / "warnings.txt") << result.warnings;
  std::error_code ec;
  fs::rename(work, entry, ec);  // atomic: the entry appears complete or not at all
  if (ec) fs::remove_all(work);  // another process built the same entry first
  result.cached = false;
  report(result, options);
  return result;
}

}  // namespace cadmus::plantdef
