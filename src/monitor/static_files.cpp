#include "static_files.hpp"

#include <fstream>
#include <sstream>

namespace cadmus::monitor {

namespace {

// No "..", no hidden files, no empty segments ("a//b"), no backslashes or NULs.
bool plain_segment(std::string_view segment) {
  return !segment.empty() && segment.front() != '.' &&
         segment.find_first_of(std::string_view("\\\0", 2)) == std::string_view::npos;
}

}  // namespace

std::optional<std::filesystem::path> static_file_path(const std::filesystem::path& root,
                                                      std::string_view request_path) {
  if (request_path.empty() || request_path.front() != '/') return std::nullopt;
  std::filesystem::path out = root;
  std::string_view rest = request_path.substr(1);
  while (!rest.empty()) {
    const auto slash = rest.find('/');
    const auto segment = rest.substr(0, slash);
    if (!plain_segment(segment)) return std::nullopt;
    out /= std::string(segment);
    rest = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
  }
  if (request_path.back() == '/') out /= "index.html";  // a folder's index
  return out;
}

std::string content_type_for(const std::filesystem::path& file) {
  const auto ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json" || ext == ".map") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".woff2") return "font/woff2";
  if (ext == ".txt") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

std::optional<std::string> read_static_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

bool ui_built(const std::filesystem::path& root) {
  std::error_code ec;
  return !root.empty() && std::filesystem::is_regular_file(root / "index.html", ec);
}

std::string ui_missing_page(const std::filesystem::path& root) {
  std::string where =
      root.empty() ? "no web root was given" : "'" + root.string() + "' has no index.html";
  for (auto& c : where) {
    if (c == '<' || c == '>' || c == '&') c = '?';
  }
  return "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>Cadmus "
         "monitor</title></head>\n"
         "<body><h1>Cadmus monitor</h1>\n"
         "<p>The monitor's browser UI was not built (" +
         where +
         "): npm was missing when Cadmus was built. Install Node.js and npm, then rebuild.</p>\n"
         "<p>The API works without it: <a href=\"api/layout\">api/layout</a>, "
         "<a href=\"api/status\">api/status</a>, api/stream (server-sent events), "
         "POST api/command. See docs/monitor.md.</p>\n</body></html>\n";
}

}  // namespace cadmus::monitor
