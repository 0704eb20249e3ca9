#include "access_token.hpp"

#include <arpa/inet.h>

#include <array>
#include <random>

namespace cadmus::monitor {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

std::optional<std::string> cookie_value(std::string_view cookies, std::string_view name) {
  while (!cookies.empty()) {
    const auto semi = cookies.find(';');
    const auto pair = trim(cookies.substr(0, semi));
    cookies = semi == std::string_view::npos ? std::string_view() : cookies.substr(semi + 1);
    const auto eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == name) {
      return std::string(pair.substr(eq + 1));
    }
  }
  return std::nullopt;
}

}  // namespace

std::string generate_token() {
  std::random_device device;  // getrandom(2) on Linux
  std::string out;
  for (int i = 0; i < 4; ++i) {
    const auto word = static_cast<std::uint32_t>(device());
    for (int shift = 28; shift >= 0; shift -= 4) out += "0123456789abcdef"[(word >> shift) & 0xfu];
  }
  return out;
}

bool is_loopback_address(std::string_view address) {
  if (address == "localhost") return true;
  const std::string text(address);
  in_addr v4{};
  if (inet_pton(AF_INET, text.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  if (inet_pton(AF_INET6, text.c_str(), &v6) == 1) {
    static constexpr std::array<unsigned char, 16> one{0, 0, 0, 0, 0, 0, 0, 0,
                                                       0, 0, 0, 0, 0, 0, 0, 1};
    return std::equal(one.begin(), one.end(), v6.s6_addr);
  }
  return false;
}

bool is_loopback_host(std::string_view host) {
  if (!host.empty() && host.front() == '[') {
    const auto close = host.find(']');
    return close != std::string_view::npos && is_loopback_address(host.substr(1, close - 1));
  }
  return is_loopback_address(host.substr(0, host.find(':')));
}

bool tokens_equal(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  }
  return diff == 0;
}

std::optional<std::string> request_token(const HttpRequest& request, std::string_view cookie_name) {
  if (const auto* auth = request.header("authorization")) {
    constexpr std::string_view bearer = "Bearer ";
    if (std::string_view(*auth).substr(0, bearer.size()) == bearer)
      return auth->substr(bearer.size());
  }
  if (const auto* t = request.header("x-cadmus-token")) return *t;
  if (const auto it = request.query.find("token"); it != request.query.end()) return it->second;
  if (const auto* cookies = request.header("cookie")) return cookie_value(*cookies, cookie_name);
  return std::nullopt;
}

}  // namespace cadmus::monitor
