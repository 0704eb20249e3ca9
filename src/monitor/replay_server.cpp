#include "cadmus/monitor/replay_server.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "cadmus/error.hpp"
#include "http_message.hpp"
#include "http_server.hpp"
#include "replay_log.hpp"
#include "scenario/parse_scenario.hpp"

namespace cadmus::monitor {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t max_points = 20000;     // frames one data request may ask for
constexpr std::size_t default_points = 2000;

HttpResponse bad_query(const std::string& why) { return error_response(400, why); }

std::optional<double> number(const std::string& text) {
  double v = 0.0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The scenario's plots, without the names the log does not record.
std::vector<std::vector<std::string>> recorded_plots(const std::vector<std::vector<std::string>>& plots,
                                                     const record::LogReader& log,
                                                     std::vector<std::string>& unknown) {
  std::vector<std::vector<std::string>> out;
  const auto& columns = log.header().layout.columns;
  for (const auto& plot : plots) {
    out.emplace_back();
    for (const auto& name : plot) {
      const bool recorded = std::any_of(columns.begin(), columns.end(), [&](const auto& c) { return c.name == name; });
      if (recorded) out.back().push_back(name);
      else unknown.push_back(name);
    }
    if (out.back().empty()) out.pop_back();
  }
  return out;
}

}  // namespace

struct ReplayServer::Impl {
  ReplayLog log;
  std::vector<std::string> unknown;
  std::string layout_text;
  std::string status_text;
  HttpServer server;  // last: its thread reads the members above

  Impl(const fs::path& file, const ReplayOptions& o)
      : log(file), server(transport(o), [this](HttpConnection&, const HttpRequest& r, std::int64_t) {
          return std::optional<HttpResponse>(api(r));
        }, nullptr) {
    ScenarioMonitorLayout chosen{o.default_plots, o.view};
    if (o.layout_for) chosen = o.layout_for(log.log().header().layout.scenario_file);
    layout_text = log.layout_json(recorded_plots(chosen.plots, log.log(), unknown), chosen.view);
    status_text = log.status_json();
  }

  static HttpServerOptions transport(const ReplayOptions& o) {
    return http_options(o, 500);  // nothing to pump: the loop only expires idle connections
  }

  HttpResponse api(const HttpRequest& request) const;
  HttpResponse data(const HttpRequest& request) const;
  HttpResponse record(const HttpRequest& request) const;
};

HttpResponse ReplayServer::Impl::api(const HttpRequest& request) const {
  const auto& path = request.path;
  if (path == "/api/command") {
    return error_response(409, "this is the replay of a recording; it takes no commands");
  }
  if (path == "/api/stream") {
    return error_response(404, "a replay has no live stream: the page reads api/data and api/record");
  }
  const bool known = path == "/api/layout" || path == "/api/status" || path == "/api/data" || path == "/api/record";
  if (!known) return error_response(404, "no API at " + path);
  if (request.method != "GET") {
    auto r = error_response(405, "use GET for " + path);
    r.headers.emplace_back("Allow", "GET");
    return r;
  }
  if (path == "/api/data") return data(request);
  if (path == "/api/record") return record(request);
  HttpResponse r;
  r.body = path == "/api/layout" ? layout_text : status_text;
  return r;
}

// ?from=S&to=S&points=N&columns=a,b: each optional (the whole run, 2000 frames, every column).
HttpResponse ReplayServer::Impl::data(const HttpRequest& request) const {
  ReplayQuery q;
  q.from = log.first_time();
  q.to = log.last_time();
  q.points = default_points;
  const auto get = [&](const char* key) -> const std::string* {
    const auto it = request.query.find(key);
    return it == request.query.end() ? nullptr : &it->second;
  };
  for (const auto* key : {"from", "to"}) {
    if (const auto* text = get(key)) {
      const auto v = number(*text);
      if (!v) return bad_query(std::string(key) + " '" + *text + "' is not a finite number of seconds");
      (std::string(key) == "from" ? q.from : q.to) = *v;
    }
  }
  if (!(q.to >= q.from)) return bad_query("to must not be before from");
  if (const auto* text = get("points")) {
    const auto v = number(*text);
    if (!v || *v < 1 || *v > static_cast<double>(max_points) || *v != std::floor(*v)) {
      return bad_query("points '" + *text + "' is not a whole number from 1 to " + std::to_string(max_points));
    }
    q.points = static_cast<std::size_t>(*v);
  }
  const auto& columns = log.log().header().layout.columns;
  const auto* names = get("columns");
  if (!names || names->empty()) {
    for (std::size_t c = 0; c < columns.size(); ++c) q.columns.push_back(c);
  } else {
    std::string_view rest = *names;
    while (!rest.empty()) {
      const auto comma = rest.find(',');
      const auto name = rest.substr(0, comma);
      rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
      const auto it = std::find_if(columns.begin(), columns.end(), [&](const auto& c) { return c.name == name; });
      if (it == columns.end()) return bad_query("the recording has no column '" + std::string(name) + "'");
      q.columns.push_back(static_cast<std::size_t>(it - columns.begin()));
    }
  }
  HttpResponse r;
  r.body = log.data_json(q);
  return r;
}

// ?t=S: the record shown at that time.
HttpResponse ReplayServer::Impl::record(const HttpRequest& request) const {
  const auto it = request.query.find("t");
  if (it == request.query.end()) return bad_query("give the time: api/record?t=SECONDS");
  const auto t = number(it->second);
  if (!t) return bad_query("t '" + it->second + "' is not a finite number of seconds");
  if (log.records() == 0) return error_response(404, "the recording holds no record");
  HttpResponse r;
  r.body = log.record_json(*t);
  return r;
}

ReplayServer::ReplayServer(const fs::path& log, ReplayOptions options)
    : impl_(std::make_unique<Impl>(log, options)) {
  impl_->server.start();
}

ReplayServer::~ReplayServer() { stop(); }

int ReplayServer::port() const noexcept { return impl_->server.port(); }
std::string ReplayServer::url() const { return impl_->server.url(); }
const std::string& ReplayServer::token() const noexcept { return impl_->server.token(); }
std::string ReplayServer::end_message() const { return impl_->log.end_message(); }
bool ReplayServer::complete() const noexcept { return impl_->log.log().complete(); }
std::size_t ReplayServer::records() const noexcept { return impl_->log.records(); }
std::string ReplayServer::scenario_file() const { return impl_->log.log().header().layout.scenario_file; }
const std::vector<std::string>& ReplayServer::unknown_plot_names() const noexcept { return impl_->unknown; }
void ReplayServer::stop() { impl_->server.stop(); }

ScenarioMonitorLayout scenario_monitor_layout(const fs::path& scenario) {
  plantdef::Diagnostics d(scenario.string());
  const auto spec = scenario::parse_scenario(scenario, d);
  if (!spec || !d.empty()) throw Error(ErrorCode::validation, d.data());
  ScenarioMonitorLayout out;
  out.view = spec->monitor.view;
  for (const auto& plot : spec->monitor.plots) {
    out.plots.emplace_back();
    for (const auto& v : plot) out.plots.back().push_back(v.text());
  }
  return out;
}

fs::path find_recorded_scenario(const std::string& named, const fs::path& log) {
  if (named.empty()) return {};
  std::error_code ec;
  const fs::path as_named(named);
  if (fs::is_regular_file(as_named, ec)) return as_named;
  if (as_named.is_relative()) {
    const auto beside = log.parent_path() / as_named.filename();
    if (fs::is_regular_file(beside, ec)) return beside;
    const auto under = log.parent_path() / as_named;
    if (fs::is_regular_file(under, ec)) return under;
  }
  return {};
}

}  // namespace cadmus::monitor
