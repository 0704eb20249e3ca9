#include "http_message.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <nlohmann/json.hpp>

#include "monitor_json.hpp"

namespace cadmus::monitor {
namespace {

using State = ParseResult::State;

ParseResult bad(int status, std::string reason) { return {State::bad, status, std::move(reason)}; }

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool is_token_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) ||
         std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// "GET /path?x=1 HTTP/1.1"
ParseResult parse_request_line(std::string_view line, HttpRequest& request) {
  const auto sp1 = line.find(' ');
  const auto sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos || line.find(' ', sp2 + 1) != std::string_view::npos) {
    return bad(400, "the request line is not 'METHOD target HTTP/1.x'");
  }
  request.method = std::string(line.substr(0, sp1));
  request.target = std::string(line.substr(sp1 + 1, sp2 - sp1 - 1));
  const auto version = line.substr(sp2 + 1);
  if (request.method.empty() ||
      !std::all_of(request.method.begin(), request.method.end(), is_token_char)) {
    return bad(400, "the request method is not a token");
  }
  if (version != "HTTP/1.1" && version != "HTTP/1.0") {
    return bad(505, "HTTP version '" + std::string(version) + "' is not 1.0 or 1.1");
  }
  if (request.target.empty() || request.target.front() != '/') {
    return bad(400, "the request target must start with '/'");
  }
  const auto q = request.target.find('?');
  auto path = percent_decode(std::string_view(request.target).substr(0, q), false);
  if (!path) return bad(400, "the request path has a broken percent escape");
  request.path = *path;
  if (q == std::string::npos) return {State::complete, 0, {}};
  std::string_view rest = std::string_view(request.target).substr(q + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const auto pair = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
    if (pair.empty()) continue;
    const auto eq = pair.find('=');
    auto key = percent_decode(pair.substr(0, eq), true);
    auto value = percent_decode(eq == std::string_view::npos ? "" : pair.substr(eq + 1), true);
    if (!key || !value) return bad(400, "the query has a broken percent escape");
    request.query[*key] = *value;
  }
  return {State::complete, 0, {}};
}

ParseResult parse_header_line(std::string_view line, HttpRequest& request) {
  const auto colon = line.find(':');
  if (colon == std::string_view::npos || colon == 0) {
    return bad(400, "header line without a name and ':'");
  }
  const auto name = line.substr(0, colon);
  if (!std::all_of(name.begin(), name.end(), is_token_char)) {
    return bad(400, "header name '" + std::string(name) + "' is not a token");
  }
  auto key = lower(name);
  const auto value = std::string(trim(line.substr(colon + 1)));
  auto [it, inserted] = request.headers.emplace(key, value);
  if (!inserted) {
    if (key == "content-length" || key == "host") {
      return bad(400, "header '" + key + "' appears twice");
    }
    it->second += ", " + value;
  }
  return {State::complete, 0, {}};
}

// The body's length from Content-Length; bodies sent otherwise are refused.
ParseResult body_length(const HttpRequest& request, std::size_t& length) {
  length = 0;
  if (request.header("transfer-encoding")) {
    return bad(501, "Transfer-Encoding is not supported; send Content-Length");
  }
  const auto* text = request.header("content-length");
  if (!text) return {State::complete, 0, {}};
  const auto* end = text->data() + text->size();
  const auto [ptr, ec] = std::from_chars(text->data(), end, length);
  if (ec != std::errc() || ptr != end || text->empty()) {
    return bad(400, "Content-Length '" + *text + "' is not a whole number");
  }
  if (length > max_body_bytes) {
    return bad(
        413, "body of " + *text + " bytes is over the limit of " + std::to_string(max_body_bytes));
  }
  return {State::complete, 0, {}};
}

}  // namespace

const std::string* HttpRequest::header(const std::string& lower_name) const {
  const auto it = headers.find(lower_name);
  return it == headers.end() ? nullptr : &it->second;
}

std::optional<std::string> percent_decode(std::string_view text, bool plus_is_space) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '%') {
      if (i + 2 >= text.size()) return std::nullopt;
      const int h = hex_value(text[i + 1]), l = hex_value(text[i + 2]);
      if (h < 0 || l < 0) return std::nullopt;
      out += static_cast<char>(h * 16 + l);
      i += 2;
    } else {
      out += plus_is_space && c == '+' ? ' ' : c;
    }
  }
  return out;
}

ParseResult parse_request(std::string_view bytes, HttpRequest& request) {
  const auto end = bytes.find("\r\n\r\n");
  if (end == std::string_view::npos) {
    if (bytes.size() > max_header_bytes) {
      return bad(431, "request headers are over the limit of " + std::to_string(max_header_bytes) +
                          " bytes");
    }
    return {};
  }
  if (end > max_header_bytes) {
    return bad(431, "request headers are over the limit of " + std::to_string(max_header_bytes) +
                        " bytes");
  }
  request = HttpRequest{};
  std::string_view head = bytes.substr(0, end);
  const auto first = head.find("\r\n");
  auto result = parse_request_line(head.substr(0, first), request);
  if (result.state == State::bad) return result;
  std::string_view rest =
      first == std::string_view::npos ? std::string_view() : head.substr(first + 2);
  while (!rest.empty()) {
    const auto eol = rest.find("\r\n");
    result = parse_header_line(rest.substr(0, eol), request);
    if (result.state == State::bad) return result;
    rest = eol == std::string_view::npos ? std::string_view() : rest.substr(eol + 2);
  }
  std::size_t length = 0;
  result = body_length(request, length);
  if (result.state == State::bad) return result;
  if (bytes.size() - (end + 4) < length) return {};
  request.body = std::string(bytes.substr(end + 4, length));
  return {State::complete, 0, {}};
}

std::string_view status_text(int status) noexcept {
  switch (status) {
    case 200:
      return "OK";
    case 202:
      return "Accepted";
    case 400:
      return "Bad Request";
    case 401:
      return "Unauthorized";
    case 403:
      return "Forbidden";
    case 404:
      return "Not Found";
    case 405:
      return "Method Not Allowed";
    case 408:
      return "Request Timeout";
    case 409:
      return "Conflict";
    case 413:
      return "Payload Too Large";
    case 415:
      return "Unsupported Media Type";
    case 422:
      return "Unprocessable Content";
    case 429:
      return "Too Many Requests";
    case 431:
      return "Request Header Fields Too Large";
    case 500:
      return "Internal Server Error";
    case 501:
      return "Not Implemented";
    case 503:
      return "Service Unavailable";
    case 505:
      return "HTTP Version Not Supported";
    default:
      return "Unknown";
  }
}

std::string serialize(const HttpResponse& response) {
  std::string out = "HTTP/1.1 " + std::to_string(response.status) + " " +
                    std::string(status_text(response.status)) + "\r\n";
  out += "Content-Type: " + response.content_type + "\r\n";
  out += "Content-Length: " + std::to_string(response.body.size()) + "\r\n";
  out += "Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n";
  for (const auto& [name, value] : response.headers) out += name + ": " + value + "\r\n";
  out += "\r\n";
  out += response.body;
  return out;
}

HttpResponse error_response(int status, const std::string& reason) {
  HttpResponse r;
  r.status = status;
  r.body = json_text(nlohmann::json{{"error", reason}, {"status", status}});
  return r;
}

}  // namespace cadmus::monitor
