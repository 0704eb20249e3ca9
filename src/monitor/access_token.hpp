// Who may use the monitor (thesis section 6.3.1): a loopback bind serves the local user; any
// other address requires a token with every request, generated when none is given.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "http_message.hpp"

namespace cadmus::monitor {

// 128 random bits from the system's generator, as 32 hexadecimal digits.
std::string generate_token();

// 127.0.0.0/8, ::1 and "localhost". Wildcards (0.0.0.0, ::) are not loopback.
bool is_loopback_address(std::string_view address);

// A Host header naming a loopback address ("127.0.0.1:8080", "localhost", "[::1]:80"):
// a page whose own name resolved to 127.0.0.1 (DNS rebinding) sends its own name instead.
bool is_loopback_host(std::string_view host);

// Compares in time independent of where the strings differ.
bool tokens_equal(std::string_view a, std::string_view b) noexcept;

// The token a request carries: "Authorization: Bearer T", "X-Cadmus-Token: T", the
// query's token=T, or the cookie `cookie_name` (set on the first page load, so that the
// page's scripts, styles and stream carry it too).
std::optional<std::string> request_token(const HttpRequest& request, std::string_view cookie_name);

}  // namespace cadmus::monitor
