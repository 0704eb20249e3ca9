#include "cadmus/monitor/monitor_server.hpp"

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
#include <cmath>
#include <cstring>
#include <deque>
#include <nlohmann/json.hpp>
#include <mutex>
#include <thread>
#include <tuple>

#include "access_token.hpp"
#include "cadmus/error.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus/link/unique_fd.hpp"
#include "command_json.hpp"
#include "http_message.hpp"
#include "monitor_json.hpp"
#include "monitor_sink.hpp"
#include "static_files.hpp"

namespace cadmus::monitor {
namespace {

using link::UniqueFd;
using State = ParseResult::State;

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
constexpr double history_s = 40.0;               // frames a new stream starts with...
constexpr std::size_t history_bytes = 4u << 20;  // ...unless they would make more than this
constexpr std::size_t history_events = 256;      // events a new stream starts with
constexpr std::int64_t request_timeout_ns = 10'000'000'000;
constexpr std::int64_t linger_timeout_ns = 2'000'000'000;
constexpr std::int64_t status_period_ns = 250'000'000;

std::int64_t monotonic_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Error bad_option(const std::string& message) {
  return Error(ErrorCode::invalid_argument, "monitor: " + message);
}

void check_options(const MonitorOptions& o) {
  if (o.port < 0 || o.port > 65535) {
    throw bad_option("port " + std::to_string(o.port) + " is outside 0..65535");
  }
  if (!(o.stream_rate_hz >= 1.0 && o.stream_rate_hz <= 60.0)) {
    throw bad_option("stream rate " + std::to_string(o.stream_rate_hz) + " Hz is outside 1..60 Hz");
  }
  for (char c : o.token) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.' &&
        c != '~') {
      throw bad_option("the token may hold only letters, digits and - _ . ~ (it goes into a URL)");
    }
  }
  if (!o.token.empty() && o.token.size() < 8)
    throw bad_option("the token is shorter than 8 characters");
  for (const auto& s : o.sensors) {
    if (s.register_id < 0 || s.register_id >= link::register_count) {
      throw bad_option("sensor register " + std::to_string(s.register_id) + " is outside 0.." +
                       std::to_string(link::register_count - 1));
    }
  }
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

std::string sse_message(std::string_view event, std::string_view data) {
  std::string out;
  out.reserve(event.size() + data.size() + 16);
  out += "event: ";
  out += event;
  out += "\ndata: ";
  out += data;  // JSON from nlohmann holds no raw newline
  out += "\n\n";
  return out;
}

struct Connection {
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
  std::string peer;      // the client's address
  bool admitted = false;  // its request passed the access check: it holds a slot
  bool dead = false;

  [[nodiscard]] std::size_t backlog() const { return out.size() - sent; }
};

}  // namespace

struct MonitorServer::Impl {
  MonitorOptions options;
  run::RecordLayout layout;
  std::vector<plant::VariableInfo> variables;
  run::CommandQueue& commands;
  const run::LiveStatus& status;
  MonitorSink sink;
  std::string token;
  bool token_required = false;
  std::string cookie_name;
  std::string layout_text;
  UniqueFd listener;
  UniqueFd wake;
  int port = 0;
  std::atomic<bool> stopping{false};
  std::thread thread;

  // The monitor thread's own state.
  std::vector<std::unique_ptr<Connection>> connections;
  std::deque<std::string> frame_history;
  std::deque<std::string> event_history;
  std::size_t history_frames = 0;
  std::size_t frame_history_bytes = 0;
  std::vector<double> frame;
  MonitorCounters counters;
  std::int64_t next_status_ns = 0;
  std::mutex score_mutex;  // set_score from the run's thread, read by this one
  std::string score_text = "null";

  Impl(MonitorOptions o, const run::RecordLayout& l, const std::vector<plant::VariableInfo>& v,
       run::CommandQueue& q, const run::LiveStatus& s)
      : options(std::move(o)),
        layout(l),
        variables(v),
        commands(q),
        status(s),
        sink(l.columns.size(),
             static_cast<std::int64_t>(std::llround(1e9 / options.stream_rate_hz))),
        frame(sink.frame_size()) {
    token_required = !options.token.empty() || options.require_token ||
                     !is_loopback_address(options.bind_address);
    token = token_required && options.token.empty() ? generate_token() : options.token;
    history_frames = static_cast<std::size_t>(history_s * options.stream_rate_hz);
    layout_text = layout_json(layout, variables, options.sensors, options.stream_rate_hz,
                              options.default_plots, options.view, options.programmed_path);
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
  HttpResponse route(Connection& c, const HttpRequest& request, std::int64_t now);
  HttpResponse command(const HttpRequest& request);
  HttpResponse static_file(const HttpRequest& request) const;
  void start_stream(Connection& c, std::int64_t now);
  void pump(std::int64_t now);
  void broadcast(const std::string& message, std::int64_t now);
  void expire(std::int64_t now);
  std::string status_text();
};

std::string MonitorServer::Impl::status_text() {
  counters.lost = sink.lost();
  counters.clients = static_cast<std::uint64_t>(std::count_if(
      connections.begin(), connections.end(),
      [](const auto& c) { return c->mode == Connection::Mode::streaming && !c->dead; }));
  std::string score;
  {
    std::lock_guard lock(score_mutex);
    score = score_text;
  }
  return status_json(status, counters, score);
}

void MonitorServer::Impl::loop() {
  while (!stopping.load()) {
    try {
      poll_once();
    } catch (const std::exception&) {
      // Out of memory in a reply or a frame: the run goes on; so does the monitor, next round.
    }
  }
  // The run's last word before the connections close: the frames and events left in the
  // sink and the final status (how the run ended), written once without waiting, so that
  // a page learns the end even from a monitor that does not linger after it.
  try {
    next_status_ns = 0;
    pump(monotonic_ns());
  } catch (const std::exception&) {
  }
  connections.clear();
  listener = UniqueFd();  // refuse new connections at once, rather than queue them unanswered
}

void MonitorServer::Impl::poll_once() {
  std::vector<pollfd> fds;
  fds.reserve(connections.size() + 2);
  fds.push_back({wake.get(), POLLIN, 0});
  fds.push_back({listener.get(), POLLIN, 0});
  for (const auto& c : connections) {
    fds.push_back({c->fd.get(), static_cast<short>(POLLIN | (c->backlog() > 0 ? POLLOUT : 0)), 0});
  }
  // Twice per stream period, so a frame waits at most half a period in the ring.
  const int timeout_ms = std::max(1, static_cast<int>(500.0 / options.stream_rate_hz));
  const int ready = ::poll(fds.data(), fds.size(), timeout_ms);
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
  pump(now);
  expire(now);
  std::erase_if(connections, [](const auto& c) { return c->dead; });
}

void MonitorServer::Impl::accept_all(std::int64_t now) {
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
void MonitorServer::Impl::make_room_to_wait() {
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
bool MonitorServer::Impl::admit(Connection& c, std::int64_t now) {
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

std::size_t MonitorServer::Impl::streams_of(const std::string& peer) const {
  return static_cast<std::size_t>(std::count_if(connections.begin(), connections.end(), [&](const auto& o) {
    return !o->dead && o->mode == Connection::Mode::streaming && o->peer == peer;
  }));
}

void MonitorServer::Impl::read_from(Connection& c, std::int64_t now) {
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
    } catch (const std::exception& e) {  // one bad request must not end the monitor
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

void MonitorServer::Impl::write_to(Connection& c, std::int64_t now) {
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

void MonitorServer::Impl::reply(Connection& c, const HttpResponse& response, std::int64_t now) {
  c.out += serialize(response);
  c.in.clear();
  c.mode = Connection::Mode::replying;
  c.since_ns = now;
  write_to(c, now);
}

std::optional<HttpResponse> MonitorServer::Impl::refuse_access(const HttpRequest& request) const {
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

void MonitorServer::Impl::handle(Connection& c, const HttpRequest& request, std::int64_t now) {
  if (auto refusal = refuse_access(request)) return reply(c, *refusal, now);
  if (!admit(c, now)) return;
  auto response = route(c, request, now);
  if (c.mode == Connection::Mode::streaming) return;
  // A page opened with ?token= hands the token on to its scripts, styles and stream.
  if (token_required && request.query.count("token")) {
    response.headers.emplace_back(
        "Set-Cookie", cookie_name + "=" + token + "; Path=/; HttpOnly; SameSite=Strict");
  }
  reply(c, response, now);
}

HttpResponse MonitorServer::Impl::route(Connection& c, const HttpRequest& request,
                                        std::int64_t now) {
  const auto& path = request.path;
  const auto allow = [&](const char* method) {
    auto r = error_response(405, "use " + std::string(method) + " for " + path);
    r.headers.emplace_back("Allow", method);
    return r;
  };
  if (path == "/api/command") return request.method == "POST" ? command(request) : allow("POST");
  if (path == "/api/layout" || path == "/api/status" || path == "/api/stream") {
    if (request.method != "GET") return allow("GET");
    HttpResponse r;
    if (path == "/api/layout") {
      r.body = layout_text;
    } else if (path == "/api/status") {
      r.body = status_text();
    } else if (streams_of(c.peer) >= max_streams_per_client) {
      return error_response(429, "this client already has " + std::to_string(max_streams_per_client) +
                                     " event streams open, the most one client may; close one");
    } else {
      start_stream(c, now);
    }
    return r;
  }
  if (path.rfind("/api/", 0) == 0 || path == "/api")
    return error_response(404, "no API at " + path);
  if (request.method != "GET") return allow("GET");
  return static_file(request);
}

HttpResponse MonitorServer::Impl::command(const HttpRequest& request) {
  const auto* type = request.header("content-type");
  if (!type || type->substr(0, type->find(';')) != "application/json") {
    return error_response(415, "send the command as Content-Type: application/json");
  }
  // Another site's page may post here from the user's browser; only our own page may.
  const auto* origin = request.header("origin");
  const auto* host = request.header("host");
  if (origin && (!host || *origin != "http://" + *host)) {
    return error_response(403, "a command from another origin ('" + *origin + "') is refused");
  }
  if (status.status.load(std::memory_order_relaxed) != run::RunStatus::running) return error_response(409, "the run has ended; it takes no more commands");
  auto parsed = parse_command(request.body, variables, options.sensors);
  if (!parsed.command) return error_response(parsed.status, parsed.reason);
  if (!commands.push(*parsed.command)) {
    return error_response(503,
                          "the command queue is full: the run has not taken the commands "
                          "already sent; try again");
  }
  HttpResponse r;
  r.status = 202;
  r.body = json_text(nlohmann::json{{"accepted", parsed.text}});
  return r;
}

HttpResponse MonitorServer::Impl::static_file(const HttpRequest& request) const {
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

void MonitorServer::Impl::start_stream(Connection& c, std::int64_t now) {
  c.in.clear();
  c.mode = Connection::Mode::streaming;
  c.since_ns = now;
  c.out +=
      "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n"
      "X-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\nretry: 1000\n\n";
  std::string history = "{\"frames\":[";
  for (std::size_t i = 0; i < frame_history.size(); ++i)
    history += (i ? "," : "") + frame_history[i];
  history += "],\"events\":[";
  for (std::size_t i = 0; i < event_history.size(); ++i)
    history += (i ? "," : "") + event_history[i];
  history += "]}";
  c.out += sse_message("history", history);
  c.out += sse_message("status", status_text());
  write_to(c, now);
}

void MonitorServer::Impl::pump(std::int64_t now) {
  while (sink.pop_frame(frame)) {
    auto text = frame_json(frame, layout.columns.size());
    ++counters.frames;
    counters.records += static_cast<std::uint64_t>(frame[2]);
    broadcast(sse_message("frame", text), now);
    frame_history_bytes += text.size();
    frame_history.push_back(std::move(text));
    while (frame_history.size() > history_frames || frame_history_bytes > history_bytes) {
      frame_history_bytes -= frame_history.front().size();
      frame_history.pop_front();
    }
  }
  for (run::EventRecord e; sink.pop_event(e);) {
    auto text = event_json(e, layout, variables);
    broadcast(sse_message("event", text), now);
    event_history.push_back(std::move(text));
    if (event_history.size() > history_events) event_history.pop_front();
  }
  if (now >= next_status_ns) {
    next_status_ns = now + status_period_ns;
    broadcast(sse_message("status", status_text()), now);
  }
}

void MonitorServer::Impl::broadcast(const std::string& message, std::int64_t now) {
  for (auto& c : connections) {
    if (c->dead || c->mode != Connection::Mode::streaming) continue;
    if (c->backlog() > max_stream_backlog_bytes) {
      c->dead = true;
      continue;
    }
    c->out += message;
    write_to(*c, now);
  }
}

void MonitorServer::Impl::expire(std::int64_t now) {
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

MonitorServer::MonitorServer(MonitorOptions options, const run::RecordLayout& layout,
                             const std::vector<plant::VariableInfo>& variables,
                             run::CommandQueue& commands, const run::LiveStatus& status) {
  check_options(options);
  impl_ = std::make_unique<Impl>(std::move(options), layout, variables, commands, status);
  impl_->thread = std::thread([impl = impl_.get()] { impl->loop(); });
}

MonitorServer::~MonitorServer() { stop(); }

run::RecordSink& MonitorServer::sink() noexcept { return impl_->sink; }

int MonitorServer::port() const noexcept { return impl_->port; }

std::string MonitorServer::url() const {
  std::string out =
      "http://" + url_host(impl_->options.bind_address) + ":" + std::to_string(impl_->port) + "/";
  if (impl_->token_required) out += "?token=" + impl_->token;
  return out;
}

const std::string& MonitorServer::token() const noexcept { return impl_->token; }

void MonitorServer::set_score(const std::vector<ScoreLine>& score) {
  std::vector<std::tuple<std::string, std::string, std::string, double>> lines;
  for (const auto& l : score) lines.emplace_back(l.name, l.unit, l.what, l.value);
  const auto text = score_json(lines);
  std::lock_guard lock(impl_->score_mutex);
  impl_->score_text = text;
}

void MonitorServer::stop() {
  if (!impl_->thread.joinable()) return;
  impl_->stopping.store(true);
  const std::uint64_t one = 1;
  [[maybe_unused]] auto n = ::write(impl_->wake.get(), &one, sizeof one);
  impl_->thread.join();
}

}  // namespace cadmus::monitor
