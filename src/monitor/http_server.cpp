#include "http_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "access_token.hpp"
#include "cadmus/error.hpp"
#include "cadmus/link/unique_fd.hpp"
#include "static_files.hpp"

namespace cadmus::monitor {

using link::UniqueFd;
using State = ParseResult::State;

namespace {

// Slots: a connection takes one of max_connections only once its request has passed
// the access check (the token, or the loopback Host); before that it waits among
// max_waiting, where a new one pushes out the oldest, so that clients which never show a
// token cannot keep out one that does. A client (an address) holds at most
// max_streams_per_client of the admitted slots as event streams.
constexpr std::size_t max_connections = 64;
constexpr std::size_t max_waiting = 32;
constexpr std::size_t max_streams_per_client = 8;
constexpr std::size_t max_request_bytes = max_header_bytes + max_body_bytes + 4;
// A stream whose unsent bytes pass this is too slow to follow and is closed; a browser's
// EventSource reconnects and starts again from the history.
constexpr std::size_t max_stream_backlog_bytes = 8u << 20;
constexpr std::int64_t request_timeout_ns = 10'000'000'000;
constexpr std::int64_t linger_timeout_ns = 2'000'000'000;

Error bad_option(const std::string& message) {
  return Error(ErrorCode::invalid_argument, "monitor: " + message);
}

void check_options(const HttpServerOptions& o) {
  if (o.port < 0 || o.port > 65535) {
    throw bad_option("port " + std::to_string(o.port) + " is outside 0..65535");
  }
  for (char c : o.token) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.' &&
        c != '~') {
      throw bad_option("the token may hold only letters, digits and - _ . ~ (it goes into a URL)");
    }
  }
  if (!o.token.empty() && o.token.size() < 8)
    throw bad_option("the token is shorter than 8 characters");
}

// A listening TCP socket on a numeric address ("localhost" is 127.0.0.1).
UniqueFd listen_on(const std::string& address, int port) {
  const std::string numeric = address == "localhost" ? "127.0.0.1" : address;
  addrinfo hints{};
  hints.ai_family = 0;  // any address family: IPv4 or IPv6 (the "unspecified" family is 0)
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICHOST | AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (getaddrinfo(numeric.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || !found) {
    throw bad_option("bind address '" + address + "' is not a numeric IPv4 or IPv6 address");
  }
  UniqueFd fd(::socket(found->ai_family, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  const int one = 1;
  const bool ok =
      fd.valid() && ::setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) == 0 &&
      ::bind(fd.get(), found->ai_addr, found->ai_addrlen) == 0 && ::listen(fd.get(), 64) == 0;
  const int error = errno;
  freeaddrinfo(found);
  if (!ok) {
    throw bad_option("cannot listen on " + address + " port " + std::to_string(port) + ": " +
                     std::strerror(error));
  }
  return fd;
}

int bound_port(int fd) {
  sockaddr_storage addr{};
  socklen_t length = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &length);
  if (addr.ss_family == AF_INET6) return ntohs(reinterpret_cast<sockaddr_in6*>(&addr)->sin6_port);
  return ntohs(reinterpret_cast<sockaddr_in*>(&addr)->sin_port);
}

// The host part of url(): a wildcard bind is reached by the machine's name.
std::string url_host(const std::string& address) {
  if (address == "0.0.0.0" || address == "::") {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) == 0 && name[0] != '\0') return name;
    return "127.0.0.1";
  }
  if (address.find(':') != std::string::npos) return "[" + address + "]";
  return address;
}

// The client's address without its port: what the stream limit counts by.
std::string peer_address(const sockaddr_storage& addr) {
  char text[INET6_ADDRSTRLEN] = {};
  if (addr.ss_family == AF_INET6) {
    ::inet_ntop(AF_INET6, &reinterpret_cast<const sockaddr_in6*>(&addr)->sin6_addr, text, sizeof text);
  } else if (addr.ss_family == AF_INET) {
    ::inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(&addr)->sin_addr, text, sizeof text);
  }
  return text;
}

}  // namespace

std::int64_t monotonic_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::string sse_message(std::string_view event, std::string_view data) {
  std::string out;
  out.reserve(event.size() + data.size() + 16);
  out += "event: ";
  out += event;
  out += "\ndata: ";
  out += data;
  out += "\n\n";
  return out;
}

struct HttpConnection {
  enum class Mode {
    reading,    // waiting for a complete request
    replying,   // writing a response, then shutting down our side
    lingering,  // our side shut: waiting for the client's end, so no reset cuts the reply
    streaming,  // server-sent events until the client goes
  };
  UniqueFd fd;
  Mode mode = Mode::reading;
  std::string in;
  std::string out;
  std::size_t sent = 0;       // bytes of `out` already written
  std::int64_t since_ns = 0;  // when the current mode began
  std::int64_t accepted_ns = 0;
  std::string peer;       // the client's address
  bool admitted = false;  // its request passed the access check: it holds a slot
  bool dead = false;

  [[nodiscard]] std::size_t backlog() const { return out.size() - sent; }
};

using Connection = HttpConnection;

struct HttpServer::Impl {
  HttpServerOptions options;
  ApiHandler api;
  Tick tick;
  std::string token;
  bool token_required = false;
  std::string cookie_name;
  UniqueFd listener;
  UniqueFd wake;
  int port = 0;
  std::atomic<bool> stopping{false};
  std::thread thread;
  std::vector<std::unique_ptr<Connection>> connections;  // the server thread's own

  Impl(HttpServerOptions o, ApiHandler a, Tick t) : options(std::move(o)), api(std::move(a)), tick(std::move(t)) {
    token_required = !options.token.empty() || options.require_token ||
                     !is_loopback_address(options.bind_address);
    token = token_required && options.token.empty() ? generate_token() : options.token;
    listener = listen_on(options.bind_address, options.port);
    port = bound_port(listener.get());
    cookie_name = "cadmus_token_" + std::to_string(port);  // cookies do not tell ports apart
    wake = UniqueFd(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC));
    if (!wake.valid())
      throw bad_option(std::string("cannot create an eventfd: ") + std::strerror(errno));
  }

  void loop();
  void poll_once();
  void accept_all(std::int64_t now);
  void make_room_to_wait();
  bool admit(Connection& c, std::int64_t now);
  [[nodiscard]] std::size_t streams_of(const std::string& peer) const;
  void read_from(Connection& c, std::int64_t now);
  void write_to(Connection& c, std::int64_t now);
  void handle(Connection& c, const HttpRequest& request, std::int64_t now);
  void reply(Connection& c, const HttpResponse& response, std::int64_t now);
  std::optional<HttpResponse> refuse_access(const HttpRequest& request) const;
  std::optional<HttpResponse> route(Connection& c, const HttpRequest& request, std::int64_t now);
  HttpResponse static_file(const HttpRequest& request) const;
  void expire(std::int64_t now);
};

void HttpServer::Impl::loop() {
  while (!stopping.load()) {
    try {
      poll_once();
    } catch (const std::exception&) {
      // Out of memory in a reply or a frame: the run goes on; so does the server, next round.
    }
  }
  try {
    if (tick) tick(monotonic_ns(), true);
  } catch (const std::exception&) {
  }
  connections.clear();
  listener = UniqueFd();  // refuse new connections at once, rather than queue them unanswered
}

void HttpServer::Impl::poll_once() {
  std::vector<pollfd> fds;
  fds.reserve(connections.size() + 2);
  fds.push_back({wake.get(), POLLIN, 0});
  fds.push_back({listener.get(), POLLIN, 0});
  for (const auto& c : connections) {
    fds.push_back({c->fd.get(), static_cast<short>(POLLIN | (c->backlog() > 0 ? POLLOUT : 0)), 0});
  }
  const int ready = ::poll(fds.data(), fds.size(), std::max(1, options.poll_timeout_ms));
  const auto now = monotonic_ns();
  if (ready > 0) {
    if (fds[0].revents & POLLIN) {
      std::uint64_t ignored = 0;
      [[maybe_unused]] auto n = ::read(wake.get(), &ignored, sizeof ignored);
    }
    // Connections first: accept_all() appends to `connections`, which fds[2..] mirror.
    for (std::size_t i = 2; i < fds.size(); ++i) {
      auto& c = *connections[i - 2];
      if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) read_from(c, now);
      if (!c.dead && (fds[i].revents & POLLOUT)) write_to(c, now);
    }
    if (fds[1].revents & POLLIN) accept_all(now);
  }
  if (tick) tick(now, false);
  expire(now);
  std::erase_if(connections, [](const auto& c) { return c->dead; });
}

void HttpServer::Impl::accept_all(std::int64_t now) {
  for (;;) {
    sockaddr_storage addr{};
    socklen_t length = sizeof addr;
    UniqueFd fd(::accept4(listener.get(), reinterpret_cast<sockaddr*>(&addr), &length,
                          SOCK_NONBLOCK | SOCK_CLOEXEC));
    if (!fd.valid()) return;  // EAGAIN: none left (or a transient error: try next round)
    make_room_to_wait();
    auto c = std::make_unique<Connection>();
    c->fd = std::move(fd);
    c->since_ns = now;
    c->accepted_ns = now;
    c->peer = peer_address(addr);
    connections.push_back(std::move(c));
  }
}

// The oldest connection still without a slot goes when max_waiting already wait.
void HttpServer::Impl::make_room_to_wait() {
  Connection* oldest = nullptr;
  std::size_t waiting = 0;
  for (auto& c : connections) {
    if (c->dead || c->admitted) continue;
    ++waiting;
    if (!oldest || c->accepted_ns < oldest->accepted_ns) oldest = c.get();
  }
  if (waiting < max_waiting || !oldest) return;
  const auto text = serialize(error_response(503, "the monitor has too many connections waiting"));
  [[maybe_unused]] auto n =
      ::send(oldest->fd.get(), text.data(), text.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  oldest->dead = true;
}

// A slot for a connection whose request passed the access check; false (and a 503 on its
// way) when all are taken.
bool HttpServer::Impl::admit(Connection& c, std::int64_t now) {
  if (c.admitted) return true;
  const auto taken = static_cast<std::size_t>(std::count_if(
      connections.begin(), connections.end(), [](const auto& o) { return o->admitted && !o->dead; }));
  if (taken >= max_connections) {
    reply(c, error_response(503, "the monitor has too many connections"), now);
    return false;
  }
  c.admitted = true;
  return true;
}

std::size_t HttpServer::Impl::streams_of(const std::string& peer) const {
  return static_cast<std::size_t>(std::count_if(connections.begin(), connections.end(), [&](const auto& o) {
    return !o->dead && o->mode == Connection::Mode::streaming && o->peer == peer;
  }));
}

void HttpServer::Impl::read_from(Connection& c, std::int64_t now) {
  char buffer[8192];
  for (;;) {
    const auto n = ::recv(c.fd.get(), buffer, sizeof buffer, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      c.dead = true;  // the client went (or reset): nothing else of ours waits on it
      return;
    }
    if (n < 0) break;
    // Only a connection still reading its request keeps what arrives.
    if (c.mode == Connection::Mode::reading) c.in.append(buffer, static_cast<std::size_t>(n));
    if (c.in.size() > max_request_bytes) break;
  }
  if (c.mode != Connection::Mode::reading) return;
  HttpRequest request;
  const auto parsed = parse_request(c.in, request);
  if (parsed.state == State::incomplete && c.in.size() <= max_request_bytes) return;
  if (parsed.state == State::complete) {
    try {
      handle(c, request, now);
    } catch (const std::exception& e) {  // one bad request must not end the server
      c.mode = Connection::Mode::reading;
      reply(c, error_response(500, std::string("the monitor failed on this request: ") + e.what()),
            now);
    }
  } else {
    reply(c,
          error_response(parsed.status ? parsed.status : 413,
                         parsed.state == State::bad ? parsed.reason : "request too large"),
          now);
  }
}

void HttpServer::Impl::write_to(Connection& c, std::int64_t now) {
  while (c.backlog() > 0) {
    const auto n =
        ::send(c.fd.get(), c.out.data() + c.sent, c.backlog(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) break;
      c.dead = true;
      return;
    }
    c.sent += static_cast<std::size_t>(n);
  }
  if (c.sent == c.out.size() || c.sent > (1u << 20)) {  // keep the buffer from growing forever
    c.out.erase(0, c.sent);
    c.sent = 0;
  }
  if (c.mode == Connection::Mode::replying && c.backlog() == 0) {
    ::shutdown(c.fd.get(), SHUT_WR);
    c.mode = Connection::Mode::lingering;
    c.since_ns = now;
  }
}

void HttpServer::Impl::reply(Connection& c, const HttpResponse& response, std::int64_t now) {
  c.out += serialize(response);
  c.in.clear();
  c.mode = Connection::Mode::replying;
  c.since_ns = now;
  write_to(c, now);
}

std::optional<HttpResponse> HttpServer::Impl::refuse_access(const HttpRequest& request) const {
  if (!token_required) {
    const auto* host = request.header("host");
    if (host && !is_loopback_host(*host)) {
      return error_response(403, "Host '" + *host +
                                     "' is not a loopback name; this monitor "
                                     "serves 127.0.0.1 only (a page that renamed it is refused)");
    }
    return std::nullopt;
  }
  const auto given = request_token(request, cookie_name);
  if (!given) {
    return error_response(401,
                          "this monitor requires a token: open the URL cadmus printed "
                          "(it ends in ?token=...), or send 'Authorization: Bearer <token>'");
  }
  if (!tokens_equal(*given, token))
    return error_response(403, "the token does not match this monitor's");
  return std::nullopt;
}

void HttpServer::Impl::handle(Connection& c, const HttpRequest& request, std::int64_t now) {
  if (auto refusal = refuse_access(request)) return reply(c, *refusal, now);
  if (!admit(c, now)) return;
  auto response = route(c, request, now);
  if (!response) return;  // a stream now
  // A page opened with ?token= hands the token on to its scripts, styles and stream.
  if (token_required && request.query.count("token")) {
    response->headers.emplace_back(
        "Set-Cookie", cookie_name + "=" + token + "; Path=/; HttpOnly; SameSite=Strict");
  }
  reply(c, *response, now);
}

std::optional<HttpResponse> HttpServer::Impl::route(Connection& c, const HttpRequest& request,
                                                    std::int64_t now) {
  const auto& path = request.path;
  if (path.rfind("/api/", 0) == 0 || path == "/api") return api(c, request, now);
  if (request.method != "GET") {
    auto r = error_response(405, "use GET for " + path);
    r.headers.emplace_back("Allow", "GET");
    return r;
  }
  return static_file(request);
}

HttpResponse HttpServer::Impl::static_file(const HttpRequest& request) const {
  if (!ui_built(options.web_root)) {
    if (request.path != "/" && request.path != "/index.html") {
      return error_response(404, "the monitor's UI was not built; no file " + request.path);
    }
    HttpResponse r;
    r.content_type = "text/html; charset=utf-8";
    r.body = ui_missing_page(options.web_root);
    return r;
  }
  const auto file = static_file_path(options.web_root, request.path);
  const auto text = file ? read_static_file(*file) : std::nullopt;
  if (!text) return error_response(404, "no file " + request.path);
  HttpResponse r;
  r.content_type = content_type_for(*file);
  r.body = *text;
  return r;
}

void HttpServer::Impl::expire(std::int64_t now) {
  for (auto& c : connections) {
    const auto age = now - c->since_ns;
    switch (c->mode) {
      case Connection::Mode::reading:
        if (age > request_timeout_ns) {
          reply(*c, error_response(408, "no complete request within 10 s"), now);
        }
        break;
      case Connection::Mode::replying:
        if (age > request_timeout_ns) c->dead = true;
        break;
      case Connection::Mode::lingering:
        if (age > linger_timeout_ns) c->dead = true;
        break;
      case Connection::Mode::streaming:
        break;
    }
  }
}

HttpServer::HttpServer(HttpServerOptions options, ApiHandler api, Tick tick) {
  check_options(options);
  impl_ = std::make_unique<Impl>(std::move(options), std::move(api), std::move(tick));
}

HttpServer::~HttpServer() { stop(); }

void HttpServer::start() {
  if (impl_->thread.joinable()) return;
  impl_->thread = std::thread([impl = impl_.get()] { impl->loop(); });
}

void HttpServer::stop() {
  if (!impl_->thread.joinable()) return;
  impl_->stopping.store(true);
  const std::uint64_t one = 1;
  [[maybe_unused]] auto n = ::write(impl_->wake.get(), &one, sizeof one);
  impl_->thread.join();
}

int HttpServer::port() const noexcept { return impl_->port; }

std::string HttpServer::url() const {
  std::string out =
      "http://" + url_host(impl_->options.bind_address) + ":" + std::to_string(impl_->port) + "/";
  if (impl_->token_required) out += "?token=" + impl_->token;
  return out;
}

const std::string& HttpServer::token() const noexcept { return impl_->token; }

bool HttpServer::token_required() const noexcept { return impl_->token_required; }

std::optional<HttpResponse> HttpServer::start_stream(HttpConnection& c, const std::string& first,
                                                     std::int64_t now) {
  if (impl_->streams_of(c.peer) >= max_streams_per_client) {
    return error_response(429, "this client already has " + std::to_string(max_streams_per_client) +
                                   " event streams open, the most one client may; close one");
  }
  c.in.clear();
  c.mode = Connection::Mode::streaming;
  c.since_ns = now;
  c.out +=
      "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n"
      "X-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\nretry: 1000\n\n";
  c.out += first;
  impl_->write_to(c, now);
  return std::nullopt;
}

void HttpServer::send(HttpConnection& c, const std::string& message, std::int64_t now) {
  c.out += message;
  impl_->write_to(c, now);
}

void HttpServer::broadcast(const std::string& message, std::int64_t now) {
  for (auto& c : impl_->connections) {
    if (c->dead || c->mode != Connection::Mode::streaming) continue;
    if (c->backlog() > max_stream_backlog_bytes) {
      c->dead = true;
      continue;
    }
    c->out += message;
    impl_->write_to(*c, now);
  }
}

std::size_t HttpServer::streams() const {
  return static_cast<std::size_t>(std::count_if(
      impl_->connections.begin(), impl_->connections.end(),
      [](const auto& c) { return c->mode == Connection::Mode::streaming && !c->dead; }));
}

}  // namespace cadmus::monitor
