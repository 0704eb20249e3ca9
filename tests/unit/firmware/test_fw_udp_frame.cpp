// UDP framing: requests encoded and replies decoded byte for byte as docs/protocols.md's
// tables and example say, and every malformed reply rejected with its reason.
#include <gtest/gtest.h>

#include <vector>

#include "cadmus_fw/udp_frame.h"

namespace {

using Bytes = std::vector<uint8_t>;

// docs/protocols.md: write 0x0230 to register 0, read registers 1 and 2, sequence 7.
const Bytes kDocRequest{0x43, 0x44, 0x01, 0x01, 0x00, 0x00, 0x00, 0x07,
                        0x01, 0x02, 0x00, 0x02, 0x30, 0x01, 0x02};
const Bytes kDocReply{0x43, 0x44, 0x01, 0x81, 0x00, 0x00, 0x00, 0x07, 0x00, 0x00, 0x00,
                      0x2a, 0x00, 0x00, 0x02, 0x01, 0x12, 0x34, 0x02, 0x00, 0x05};

cadmus_udp_request doc_request() {
  cadmus_udp_request req{};
  req.sequence = 7;
  req.n_writes = 1;
  req.writes[0] = {0, 0x0230};
  req.n_reads = 2;
  req.reads[0] = 1;
  req.reads[1] = 2;
  return req;
}

Bytes encode(const cadmus_udp_request& req, size_t cap = CADMUS_UDP_REQUEST_MAX) {
  Bytes buf(cap);
  const int n = cadmus_udp_encode_request(&req, buf.data(), buf.size());
  if (n < 0) return {};
  buf.resize(static_cast<size_t>(n));
  return buf;
}

int decode(const Bytes& d, const cadmus_udp_request& req, cadmus_udp_reply* reply) {
  return cadmus_udp_decode_reply(d.data(), d.size(), &req, reply);
}

TEST(UdpFrameEncode, ProtocolDocumentExample) { EXPECT_EQ(encode(doc_request()), kDocRequest); }

TEST(UdpFrameEncode, SequenceIsBigEndianAndEmptyRequestIsTheHeader) {
  cadmus_udp_request req{};
  req.sequence = 0x01020304;
  EXPECT_EQ(encode(req), (Bytes{0x43, 0x44, 0x01, 0x01, 0x01, 0x02, 0x03, 0x04, 0x00, 0x00}));
}

TEST(UdpFrameEncode, LargestRequestHas26WritesAnd26Reads) {
  cadmus_udp_request req{};
  req.n_writes = req.n_reads = 26;
  for (uint8_t i = 0; i < 26; ++i) {
    req.writes[i] = {i, static_cast<uint16_t>(0x0100 * i + 0xFF)};
    req.reads[i] = static_cast<uint8_t>(25 - i);
  }
  const Bytes d = encode(req);
  ASSERT_EQ(d.size(), 10u + 3u * 26u + 26u);
  EXPECT_EQ(d.size(), CADMUS_UDP_REQUEST_MAX);
  EXPECT_EQ(d[8], 26);
  EXPECT_EQ(d[9], 26);
  EXPECT_EQ((Bytes{d[10 + 3 * 25], d[11 + 3 * 25], d[12 + 3 * 25]}), (Bytes{25, 0x19, 0xFF}));
  EXPECT_EQ(d.back(), 0);
}

TEST(UdpFrameEncode, RefusesWhatTheFramingCannotCarry) {
  cadmus_udp_request req = doc_request();
  uint8_t buf[CADMUS_UDP_REQUEST_MAX];
  EXPECT_EQ(cadmus_udp_encode_request(&req, buf, kDocRequest.size() - 1), CADMUS_E_ARG);
  EXPECT_EQ(cadmus_udp_encode_request(&req, buf, kDocRequest.size()),
            static_cast<int>(kDocRequest.size()));
  req.n_writes = 27;
  EXPECT_EQ(cadmus_udp_encode_request(&req, buf, sizeof buf), CADMUS_E_ARG);
  req = doc_request();
  req.n_reads = 27;
  EXPECT_EQ(cadmus_udp_encode_request(&req, buf, sizeof buf), CADMUS_E_ARG);
  req = doc_request();
  req.writes[0].reg = 26;
  EXPECT_EQ(cadmus_udp_encode_request(&req, buf, sizeof buf), CADMUS_E_ARG);
  req = doc_request();
  req.reads[1] = 26;
  EXPECT_EQ(cadmus_udp_encode_request(&req, buf, sizeof buf), CADMUS_E_ARG);
}

TEST(UdpFrameDecode, ProtocolDocumentExample) {
  cadmus_udp_reply reply{};
  ASSERT_EQ(decode(kDocReply, doc_request(), &reply), CADMUS_OK);
  EXPECT_EQ(reply.sequence, 7u);
  EXPECT_EQ(reply.step_index, 42u);
  EXPECT_EQ(reply.status, CADMUS_UDP_RUNNING);
  EXPECT_EQ(reply.refused, 0);
  ASSERT_EQ(reply.n_reads, 2);
  EXPECT_EQ(reply.reads[0].reg, 1);
  EXPECT_EQ(reply.reads[0].value, 0x1234);
  EXPECT_EQ(reply.reads[1].reg, 2);
  EXPECT_EQ(reply.reads[1].value, 0x0005);
  uint16_t v = 0;
  ASSERT_EQ(cadmus_udp_reply_value(&reply, 2, &v), CADMUS_OK);
  EXPECT_EQ(v, 5);
  EXPECT_EQ(cadmus_udp_reply_value(&reply, 0, &v), CADMUS_E_ARG)
      << "register 0 was written, not read";
}

TEST(UdpFrameDecode, StatusRefusedAndLargeStepIndex) {
  Bytes d = kDocReply;
  d[8] = d[9] = d[10] = d[11] = 0xFF;
  d[12] = CADMUS_UDP_FINISHED;
  d[13] = 2;
  cadmus_udp_reply reply{};
  ASSERT_EQ(decode(d, doc_request(), &reply), CADMUS_OK);
  EXPECT_EQ(reply.step_index, 0xFFFFFFFFu);
  EXPECT_EQ(reply.status, CADMUS_UDP_FINISHED);
  EXPECT_EQ(reply.refused, 2);
  d[12] = CADMUS_UDP_STALLED;
  ASSERT_EQ(decode(d, doc_request(), &reply), CADMUS_OK);
  EXPECT_EQ(reply.status, CADMUS_UDP_STALLED);
}

TEST(UdpFrameDecode, ReplyWithoutReads) {
  cadmus_udp_request req{};
  req.sequence = 1;
  const Bytes d{0x43, 0x44, 0x01, 0x81, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};
  cadmus_udp_reply reply{};
  ASSERT_EQ(decode(d, req, &reply), CADMUS_OK);
  EXPECT_EQ(reply.n_reads, 0);
}

struct Malformed {
  const char* what;
  Bytes bytes;
  int expected;
};

Bytes with(size_t at, uint8_t value) {
  Bytes d = kDocReply;
  d[at] = value;
  return d;
}

Bytes cut(size_t n) { return Bytes(kDocReply.begin(), kDocReply.begin() + static_cast<long>(n)); }

Bytes longer() {
  Bytes d = kDocReply;
  d.push_back(0);
  return d;
}

// A well-formed reply to the request with one read too few (R = 1, length 18).
Bytes one_read() {
  Bytes d = cut(18);
  d[14] = 1;
  return d;
}

TEST(UdpFrameDecode, MalformedRepliesAreRejectedWithTheirReason) {
  const Malformed cases[] = {
      {"empty", {}, CADMUS_E_LENGTH},
      {"14 bytes, shorter than the header", cut(14), CADMUS_E_LENGTH},
      {"magic byte 0", with(0, 0x44), CADMUS_E_MAGIC},
      {"magic byte 1", with(1, 0x43), CADMUS_E_MAGIC},
      {"version 2", with(2, 2), CADMUS_E_VERSION},
      {"version 0", with(2, 0), CADMUS_E_VERSION},
      {"type 0x01: a request, not a reply", with(3, 0x01), CADMUS_E_TYPE},
      {"type 0x82", with(3, 0x82), CADMUS_E_TYPE},
      {"one byte missing", cut(20), CADMUS_E_LENGTH},
      {"one byte extra", longer(), CADMUS_E_LENGTH},
      {"R says 3 reads in 2 reads' bytes", with(14, 3), CADMUS_E_LENGTH},
      {"sequence 8", with(7, 8), CADMUS_E_SEQUENCE},
      {"sequence's high byte", with(4, 1), CADMUS_E_SEQUENCE},
      {"one read where the request had two", one_read(), CADMUS_E_MISMATCH},
      {"register 3 where the request read 2", with(18, 3), CADMUS_E_MISMATCH},
      {"reads swapped",
       [] {
         Bytes d = with(15, 2);
         d[18] = 1;
         return d;
       }(),
       CADMUS_E_MISMATCH},
  };
  for (const Malformed& c : cases) {
    cadmus_udp_reply reply{};
    EXPECT_EQ(decode(c.bytes, doc_request(), &reply), c.expected) << c.what;
  }
}

}  // namespace
