#include "cadmus/monitor/monitor_server.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <tuple>

#include "cadmus/error.hpp"
#include "cadmus/link/register_map.hpp"
#include "command_json.hpp"
#include "http_message.hpp"
#include "http_server.hpp"
#include "monitor_json.hpp"
#include "monitor_sink.hpp"

namespace cadmus::monitor {
namespace {

constexpr double history_s = 40.0;               // frames a new stream starts with...
constexpr std::size_t history_bytes = 4u << 20;  // ...unless they would make more than this
constexpr std::size_t history_events = 256;      // events a new stream starts with
constexpr std::int64_t status_period_ns = 250'000'000;

Error bad_option(const std::string& message) {
  return Error(ErrorCode::invalid_argument, "monitor: " + message);
}

// What the transport does not check itself (the port and token: HttpServer).
void check_options(const MonitorOptions& o) {
  if (!(o.stream_rate_hz >= 1.0 && o.stream_rate_hz <= 60.0)) {
    throw bad_option("stream rate " + std::to_string(o.stream_rate_hz) + " Hz is outside 1..60 Hz");
  }
  for (const auto& s : o.sensors) {
    if (s.register_id < 0 || s.register_id >= link::register_count) {
      throw bad_option("sensor register " + std::to_string(s.register_id) + " is outside 0.." +
                       std::to_string(link::register_count - 1));
    }
  }
}

HttpServerOptions transport_options(const MonitorOptions& o) {
  // Twice per stream period, so a frame waits at most half a period in the ring.
  return http_options(o, std::max(1, static_cast<int>(500.0 / o.stream_rate_hz)));
}

}  // namespace

struct MonitorServer::Impl {
  MonitorOptions options;
  run::RecordLayout layout;
  std::vector<plant::VariableInfo> variables;
  run::CommandQueue& commands;
  const run::LiveStatus& status;
  MonitorSink sink;
  std::string layout_text;

  // The server thread's own state.
  std::deque<std::string> frame_history;
  std::deque<std::string> event_history;
  std::size_t history_frames = 0;
  std::size_t frame_history_bytes = 0;
  std::vector<double> frame;
  MonitorCounters counters;
  std::int64_t next_status_ns = 0;
  std::mutex score_mutex;  // set_score from the run's thread, read by this one
  std::string score_text = "null";
  // Last: its thread calls the members above, so it goes (joined) before they do.
  HttpServer server;

  Impl(MonitorOptions o, const run::RecordLayout& l, const std::vector<plant::VariableInfo>& v,
       run::CommandQueue& q, const run::LiveStatus& s)
      : options(std::move(o)),
        layout(l),
        variables(v),
        commands(q),
        status(s),
        sink(l.columns.size(),
             static_cast<std::int64_t>(std::llround(1e9 / options.stream_rate_hz))),
        frame(sink.frame_size()),
        server(
            transport_options(options),
            [this](HttpConnection& c, const HttpRequest& r, std::int64_t now) { return api(c, r, now); },
            [this](std::int64_t now, bool last) {
              // The run's last word: the frames and events left in the sink and the final
              // status (how the run ended), so that a page learns the end even from a
              // monitor that does not linger after it.
              if (last) next_status_ns = 0;
              pump(now);
            }) {
    history_frames = static_cast<std::size_t>(history_s * options.stream_rate_hz);
    layout_text = layout_json(layout, variables, options.sensors, options.stream_rate_hz,
                              options.default_plots, options.view, options.programmed_path);
  }

  std::optional<HttpResponse> api(HttpConnection& c, const HttpRequest& request, std::int64_t now);
  HttpResponse command(const HttpRequest& request);
  std::optional<HttpResponse> start_stream(HttpConnection& c, std::int64_t now);
  void pump(std::int64_t now);
  std::string status_text();
};

std::string MonitorServer::Impl::status_text() {
  counters.lost = sink.lost();
  counters.clients = server.streams();
  std::string score;
  {
    std::lock_guard lock(score_mutex);
    score = score_text;
  }
  return status_json(status, counters, score);
}

std::optional<HttpResponse> MonitorServer::Impl::api(HttpConnection& c, const HttpRequest& request,
                                                     std::int64_t now) {
  const auto& path = request.path;
  const auto allow = [&](const char* method) {
    auto r = error_response(405, "use " + std::string(method) + " for " + path);
    r.headers.emplace_back("Allow", method);
    return r;
  };
  if (path == "/api/command") return request.method == "POST" ? command(request) : allow("POST");
  if (path != "/api/layout" && path != "/api/status" && path != "/api/stream")
    return error_response(404, "no API at " + path);
  if (request.method != "GET") return allow("GET");
  if (path == "/api/stream") return start_stream(c, now);
  HttpResponse r;
  r.body = path == "/api/layout" ? layout_text : status_text();
  return r;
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

// A new stream starts with the recent frames and events, then the status.
std::optional<HttpResponse> MonitorServer::Impl::start_stream(HttpConnection& c, std::int64_t now) {
  std::string history = "{\"frames\":[";
  for (std::size_t i = 0; i < frame_history.size(); ++i)
    history += (i ? "," : "") + frame_history[i];
  history += "],\"events\":[";
  for (std::size_t i = 0; i < event_history.size(); ++i)
    history += (i ? "," : "") + event_history[i];
  history += "]}";
  if (auto refused = server.start_stream(c, sse_message("history", history), now)) return refused;
  server.send(c, sse_message("status", status_text()), now);
  return std::nullopt;
}

void MonitorServer::Impl::pump(std::int64_t now) {
  while (sink.pop_frame(frame)) {
    auto text = frame_json(frame, layout.columns.size());
    ++counters.frames;
    counters.records += static_cast<std::uint64_t>(frame[2]);
    server.broadcast(sse_message("frame", text), now);
    frame_history_bytes += text.size();
    frame_history.push_back(std::move(text));
    while (frame_history.size() > history_frames || frame_history_bytes > history_bytes) {
      frame_history_bytes -= frame_history.front().size();
      frame_history.pop_front();
    }
  }
  for (run::EventRecord e; sink.pop_event(e);) {
    auto text = event_json(e, layout, variables);
    server.broadcast(sse_message("event", text), now);
    event_history.push_back(std::move(text));
    if (event_history.size() > history_events) event_history.pop_front();
  }
  if (now >= next_status_ns) {
    next_status_ns = now + status_period_ns;
    server.broadcast(sse_message("status", status_text()), now);
  }
}

MonitorServer::MonitorServer(MonitorOptions options, const run::RecordLayout& layout,
                             const std::vector<plant::VariableInfo>& variables,
                             run::CommandQueue& commands, const run::LiveStatus& status) {
  check_options(options);
  impl_ = std::make_unique<Impl>(std::move(options), layout, variables, commands, status);
  impl_->server.start();
}

MonitorServer::~MonitorServer() { stop(); }

run::RecordSink& MonitorServer::sink() noexcept { return impl_->sink; }

int MonitorServer::port() const noexcept { return impl_->server.port(); }

std::string MonitorServer::url() const { return impl_->server.url(); }

const std::string& MonitorServer::token() const noexcept { return impl_->server.token(); }

void MonitorServer::set_score(const std::vector<ScoreLine>& score) {
  std::vector<std::tuple<std::string, std::string, std::string, double>> lines;
  for (const auto& l : score) lines.emplace_back(l.name, l.unit, l.what, l.value);
  const auto text = score_json(lines);
  std::lock_guard lock(impl_->score_mutex);
  impl_->score_text = text;
}

void MonitorServer::stop() { impl_->server.stop(); }

}  // namespace cadmus::monitor
