// The monitor's HTTP subset, without sockets: request parsing in pieces, limits, percent
// decoding, and which request paths map to files of the UI folder.
#include <gtest/gtest.h>

#include "monitor/access_token.hpp"
#include "monitor/http_message.hpp"
#include "monitor/static_files.hpp"

using cadmus::monitor::HttpRequest;
using cadmus::monitor::parse_request;
using cadmus::monitor::ParseResult;
using State = ParseResult::State;

TEST(MonitorHttp, ARequestIsCompleteOnlyWithItsWholeBody) {
  const std::string full =
      "POST /api/command?token=a%20b+c&x HTTP/1.1\r\nHost: 127.0.0.1:1\r\nContent-Type: "
      "application/json\r\n"
      "Content-Length: 19\r\nX-Twice: 1\r\nx-twice: 2\r\n\r\n{\"command\":\"pause\"}";
  HttpRequest r;
  for (std::size_t n = 0; n < full.size(); ++n) {
    EXPECT_EQ(parse_request(std::string_view(full).substr(0, n), r).state, State::incomplete) << n;
  }
  ASSERT_EQ(parse_request(full, r).state, State::complete);
  EXPECT_EQ(r.method, "POST");
  EXPECT_EQ(r.path, "/api/command");
  EXPECT_EQ(r.query.at("token"), "a b c");
  EXPECT_EQ(r.query.at("x"), "");
  EXPECT_EQ(*r.header("content-type"), "application/json");
  EXPECT_EQ(*r.header("x-twice"), "1, 2");
  EXPECT_EQ(r.body, R"({"command":"pause"})");
}

TEST(MonitorHttp, LimitsAndUnsupportedFramingAreRefusedWithTheirStatus) {
  HttpRequest r;
  const auto big = parse_request("GET / HTTP/1.1\r\nX: " + std::string(20000, 'a'), r);
  EXPECT_EQ(big.state, State::bad);
  EXPECT_EQ(big.status, 431);
  const auto body = parse_request("POST / HTTP/1.1\r\nContent-Length: 70000\r\n\r\n", r);
  EXPECT_EQ(body.status, 413);
  EXPECT_NE(body.reason.find("70000"), std::string::npos);
  EXPECT_EQ(parse_request("POST / HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n", r).status, 501);
  EXPECT_EQ(parse_request("GET / HTTP/1.1\r\nContent-Length: -1\r\n\r\n", r).status, 400);
  EXPECT_EQ(parse_request("GET / HTTP/1.1\r\nBad Name: 1\r\n\r\n", r).status, 400);
  EXPECT_EQ(parse_request("GET  / HTTP/1.1\r\n\r\n", r).status, 400);
}

TEST(MonitorHttp, PercentDecodingRefusesBrokenEscapes) {
  using cadmus::monitor::percent_decode;
  EXPECT_EQ(percent_decode("a%2Fb%2f", false), "a/b/");
  EXPECT_EQ(percent_decode("a+b", false), "a+b");
  EXPECT_EQ(percent_decode("a+b", true), "a b");
  EXPECT_FALSE(percent_decode("%", false));
  EXPECT_FALSE(percent_decode("%4", false));
  EXPECT_FALSE(percent_decode("%zz", false));
}

TEST(MonitorHttp, StaticPathsStayInsideTheUiFolder) {
  using cadmus::monitor::static_file_path;
  const std::filesystem::path root = "/srv/ui";
  EXPECT_EQ(static_file_path(root, "/"), root / "index.html");
  EXPECT_EQ(static_file_path(root, "/assets/app.js"), root / "assets" / "app.js");
  EXPECT_EQ(static_file_path(root, "/docs/"), root / "docs" / "index.html");
  for (const char* bad :
       {"", "x", "/..", "/../etc/passwd", "/a/../../b", "/.git/config", "/a//b", "/a\\b"}) {
    EXPECT_FALSE(static_file_path(root, bad)) << bad;
  }
  EXPECT_EQ(cadmus::monitor::content_type_for("x/app.css"), "text/css; charset=utf-8");
  EXPECT_EQ(cadmus::monitor::content_type_for("x/blob"), "application/octet-stream");
}

TEST(MonitorHttp, TokensComeFromHeaderQueryOrCookie) {
  using cadmus::monitor::request_token;
  HttpRequest r;
  EXPECT_FALSE(request_token(r, "c"));
  r.query["token"] = "q";
  EXPECT_EQ(request_token(r, "c"), "q");
  r.headers["cookie"] = "a=1; c=k; d=2";
  r.query.clear();
  EXPECT_EQ(request_token(r, "c"), "k");
  r.headers["x-cadmus-token"] = "x";
  EXPECT_EQ(request_token(r, "c"), "x");
  r.headers["authorization"] = "Bearer b";
  EXPECT_EQ(request_token(r, "c"), "b");
  EXPECT_TRUE(cadmus::monitor::tokens_equal("abc", "abc"));
  EXPECT_FALSE(cadmus::monitor::tokens_equal("abc", "abd"));
  EXPECT_FALSE(cadmus::monitor::tokens_equal("abc", "ab"));
  EXPECT_TRUE(cadmus::monitor::is_loopback_host("127.0.0.1:8080"));
  EXPECT_TRUE(cadmus::monitor::is_loopback_host("[::1]:8080"));
  EXPECT_FALSE(cadmus::monitor::is_loopback_host("evil.example:8080"));
  EXPECT_FALSE(cadmus::monitor::is_loopback_host("127.0.0.1.evil.example"));
}
