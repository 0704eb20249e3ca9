// The small part of HTTP/1.1 the monitor speaks (thesis sections 4.3.3 and 6.3.1): one request per
// connection, Content-Length bodies, responses that close the connection.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cadmus::monitor {

struct HttpRequest {
  std::string method;                          // "GET", "POST"
  std::string target;                          // as sent: "/api/stream?token=ab"
  std::string path;                            // percent-decoded: "/api/stream"
  std::map<std::string, std::string> query;    // decoded
  std::map<std::string, std::string> headers;  // names in lower case
  std::string body;

  [[nodiscard]] const std::string* header(const std::string& lower_name) const;
};

// What the parser made of the bytes received so far. `status` is the HTTP status to
// answer a bad request with (400, 413, 431, 501, 505) and `reason` says why.
struct ParseResult {
  enum class State { incomplete, complete, bad } state = State::incomplete;
  int status = 0;
  std::string reason;
};

inline constexpr std::size_t max_header_bytes = 16 * 1024;
inline constexpr std::size_t max_body_bytes = 64 * 1024;

// Parses one request from the start of `bytes` into `request`.
ParseResult parse_request(std::string_view bytes, HttpRequest& request);

// "%2F" -> "/", and in a query "+" -> " "; nullopt for a broken escape.
std::optional<std::string> percent_decode(std::string_view text, bool plus_is_space);

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  // extra ones
};

// Status line, headers (Content-Length, Connection: close, no caching) and body.
std::string serialize(const HttpResponse& response);
std::string_view status_text(int status) noexcept;

// A JSON error body: {"error": reason, "status": status}.
HttpResponse error_response(int status, const std::string& reason);

}  // namespace cadmus::monitor
