// The monitor's UI files, served from the folder the web build wrote (thesis section 6.3.1);
// when the UI was not built, a plain page that says so and points at the API.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace cadmus::monitor {

// The file under `root` a request path names ("/" and ".../" name index.html), or
// nullopt for a path that would leave `root` or holds an empty or dot segment.
std::optional<std::filesystem::path> static_file_path(const std::filesystem::path& root,
                                                      std::string_view request_path);

// "text/html; charset=utf-8", "text/javascript", ... by extension.
std::string content_type_for(const std::filesystem::path& file);

// The whole file, or nullopt when it is not a readable regular file.
std::optional<std::string> read_static_file(const std::filesystem::path& file);

bool ui_built(const std::filesystem::path& root);

// Served at "/" when `root` has no index.html.
std::string ui_missing_page(const std::filesystem::path& root);

}  // namespace cadmus::monitor
