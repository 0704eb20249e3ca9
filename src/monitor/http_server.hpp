// The monitor's HTTP transport, shared by the live monitor and the replay of a recording
// (thesis section 6.3.1): one thread polling a listening socket and its connections, one
// request per connection, the access rule (127.0.0.1 by default, a token on any other
// address), files only from the UI folder, bounded requests, connections and streams.
// What a request to /api/... means is the service's: it is handed every such request that
// passed the access check.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "http_message.hpp"

namespace cadmus::monitor {

struct HttpConnection;

struct HttpServerOptions {
  std::string bind_address = "127.0.0.1";  // numeric IPv4 or IPv6, or "localhost"
  int port = 0;                            // 0: any free port
  std::string token;                       // see MonitorOptions::token
  bool require_token = false;
  std::filesystem::path web_root;          // the built UI; without it, a plain page
  int poll_timeout_ms = 100;               // how often tick() runs when nothing happens
};

// The access fields the live and the replay options share (bind address, port, token,
// UI folder), with the loop's period.
template <class Options>
HttpServerOptions http_options(const Options& o, int poll_timeout_ms) {
  HttpServerOptions t;
  t.bind_address = o.bind_address;
  t.port = o.port;
  t.token = o.token;
  t.require_token = o.require_token;
  t.web_root = o.web_root;
  t.poll_timeout_ms = poll_timeout_ms;
  return t;
}

class HttpServer {
 public:
  // Answers a request to /api/... that passed the access check; nullopt once it has
  // turned the connection into a stream (start_stream).
  using ApiHandler =
      std::function<std::optional<HttpResponse>(HttpConnection&, const HttpRequest&, std::int64_t now)>;
  // Called on the server's thread after every round of the poll loop, and once more
  // with `last` set when the server stops, before the connections close: what it sends
  // then (written once, without waiting) is the streams' last word.
  using Tick = std::function<void(std::int64_t now, bool last)>;

  // Throws cadmus::Error (invalid_argument) naming the address, port or token when the
  // socket cannot be bound or an option is out of range.
  HttpServer(HttpServerOptions options, ApiHandler api, Tick tick);
  ~HttpServer();  // stop()
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  void start();  // the thread; the handlers run on it from now on
  void stop();   // closes every connection and joins the thread; idempotent

  [[nodiscard]] int port() const noexcept;
  [[nodiscard]] std::string url() const;  // with "?token=..." when one is required
  [[nodiscard]] const std::string& token() const noexcept;  // empty when none is required
  [[nodiscard]] bool token_required() const noexcept;

  // On the server's thread only (from the handlers). The connection becomes a stream of
  // server-sent events that starts with `first`; an error response (429) when its client
  // already has the most streams one client may.
  std::optional<HttpResponse> start_stream(HttpConnection& c, const std::string& first, std::int64_t now);
  // Appends to one stream.
  void send(HttpConnection& c, const std::string& message, std::int64_t now);
  // Appends to every stream; one too slow to follow is closed.
  void broadcast(const std::string& message, std::int64_t now);
  [[nodiscard]] std::size_t streams() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// "event: NAME\ndata: DATA\n\n" (DATA is JSON, which holds no raw newline).
std::string sse_message(std::string_view event, std::string_view data);

std::int64_t monotonic_ns();

}  // namespace cadmus::monitor
