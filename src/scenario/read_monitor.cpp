// `monitor:` true, or {enabled, bind, port, token, rate, start_paused, linger, plots, view}.
#include <netdb.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

// As the monitor listens: a numeric IPv4 or IPv6 address, or localhost.
bool numeric_address(const std::string& address) {
  if (address == "localhost") return true;
  addrinfo hints{};
  hints.ai_flags = AI_NUMERICHOST;
  addrinfo* found = nullptr;
  const bool ok = ::getaddrinfo(address.c_str(), nullptr, &hints, &found) == 0 && found;
  if (found) ::freeaddrinfo(found);
  return ok;
}

// The token goes into a URL and must not be guessable at a glance (MonitorServer's rule).
void check_token(SectionReader& r, const YAML::Node& t, const std::string& token) {
  const bool url_safe = std::all_of(token.begin(), token.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '~';
  });
  if (!url_safe) {
    r.error(t, "monitor token may hold only letters, digits and - _ . ~ (it goes into a URL)");
  } else if (!token.empty() && token.size() < 8) {
    r.error(t, "monitor token is " + std::to_string(token.size()) + " characters long; it needs at least 8");
  }
}

void server(SectionReader& r, const YAML::Node& n, MonitorSpec& m) {
  if (const auto e = n["enabled"]) m.enabled = r.scalar(e, "monitor enabled").value_or("true") == "true";
  if (const auto b = n["bind"]) {
    m.bind_at = SectionReader::at(b);
    m.bind_address = r.scalar(b, "monitor bind address").value_or("127.0.0.1");
    if (!numeric_address(m.bind_address)) {
      r.error(b, "monitor bind address '" + m.bind_address +
                     "' is not a numeric IPv4 or IPv6 address or localhost (host names are not looked up)");
    }
  }
  if (const auto p = n["port"]) {
    m.port = static_cast<int>(r.integer(p, "monitor port").value_or(0));
    if (m.port < 0 || m.port > 65535) r.error(p, "monitor port must be 0 (any free port) to 65535");
  }
  if (const auto t = n["token"]) {
    m.token = r.scalar(t, "monitor token").value_or("");
    check_token(r, t, m.token);
  }
  if (const auto rate = n["rate"]) {
    m.rate_hz = r.number(rate, "monitor rate").value_or(30.0);
    if (!(m.rate_hz >= 1.0 && m.rate_hz <= 60.0)) {
      r.error(rate, "monitor rate must be 1 to 60 frames per second, got " + rate.Scalar());
    }
  }
  if (const auto p = n["start_paused"]) m.start_paused = r.scalar(p, "start_paused").value_or("false") == "true";
  if (const auto l = n["linger"]) {
    if (const auto v = r.number(l, "monitor linger")) {
      m.linger_s = *v;
      r.seconds_in_range(l, "linger", *v);
    }
  }
}

// `plots: [[signal], [error_az, error_el]]`: what the page plots when it opens.
void plots(SectionReader& r, const YAML::Node& p, MonitorSpec& m) {
  if (!p.IsSequence() || p.size() == 0 || p.size() > 4) {
    return r.error(p, "monitor plots must be a list of 1 to 4 plots, each a list of names: [[signal], [error_az, error_el]]");
  }
  for (const auto& plot : p) {
    if (!plot.IsSequence() || plot.size() == 0) {
      r.error(plot, "a monitor plot must be a list of names: [error_az, error_el]");
      continue;
    }
    m.plots.emplace_back();
    for (const auto& name : plot) {
      if (auto ref = r.variable(name, "a plotted variable")) m.plots.back().push_back(*ref);
    }
  }
}

}  // namespace

void read_monitor(SectionReader& r, const YAML::Node& n, MonitorSpec& m) {
  if (n.IsScalar()) {  // `monitor: true`
    m.enabled = r.scalar(n, "monitor").value_or("false") == "true";
    return;
  }
  if (!r.expect_map(n, "monitor")) return;
  r.check_keys(n, "monitor", "monitor");
  m.enabled = true;
  server(r, n, m);
  if (const auto p = n["plots"]) plots(r, p, m);
  if (const auto v = n["view"]) {
    r.choose<std::string>(v, "monitor view", {{"antenna", "antenna"}, {"cnc", "cnc"}, {"none", "none"}}, m.view);
  }
}

}  // namespace cadmus::scenario
