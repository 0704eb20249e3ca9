// The monitor's HTTP request parser: any bytes a client may send. A request
// it calls complete must have a method, a path that starts with '/', and no
// header or body beyond the documented bounds; a bad one must carry the
// status to answer it with.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "monitor/http_message.hpp"

namespace mon = cadmus::monitor;
using cadmus::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  mon::HttpRequest request;
  const auto r = mon::parse_request(bytes, request);
  switch (r.state) {
    case mon::ParseResult::State::complete:
      require(!request.method.empty(), "a complete request without a method");
      require(!request.path.empty() && request.path[0] == '/', "a path that is not absolute");
      require(request.body.size() <= mon::max_body_bytes, "a body beyond the bound");
      break;
    case mon::ParseResult::State::bad:
      require(r.status >= 400 && r.status < 600, "a bad request without an error status");
      require(!r.reason.empty(), "a bad request without a reason");
      (void)mon::serialize(mon::error_response(r.status, r.reason));
      break;
    case mon::ParseResult::State::incomplete:
      require(size <= mon::max_header_bytes + mon::max_body_bytes + 4, "waiting for more than the bounds allow");
      break;
  }
  (void)mon::percent_decode(bytes, true);
  return 0;
}
