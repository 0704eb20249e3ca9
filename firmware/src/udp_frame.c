/* UDP framing (see cadmus_fw/udp_frame.h): big-endian fields at the offsets of
 * docs/protocols.md. */
#include "cadmus_fw/udp_frame.h"

static void put_u16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)(v >> 8);
  p[1] = (uint8_t)(v & 0xFFu);
}

static void put_u32(uint8_t* p, uint32_t v) {
  p[0] = (uint8_t)(v >> 24);
  p[1] = (uint8_t)((v >> 16) & 0xFFu);
  p[2] = (uint8_t)((v >> 8) & 0xFFu);
  p[3] = (uint8_t)(v & 0xFFu);
}

static uint16_t get_u16(const uint8_t* p) { return (uint16_t)((unsigned)p[0] << 8 | p[1]); }

static uint32_t get_u32(const uint8_t* p) {
  return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | (uint32_t)p[3];
}

static int request_is_valid(const cadmus_udp_request* req) {
  unsigned i;
  if (req->n_writes > CADMUS_REGISTER_COUNT || req->n_reads > CADMUS_REGISTER_COUNT) return 0;
  for (i = 0; i < req->n_writes; ++i)
    if (req->writes[i].reg >= CADMUS_REGISTER_COUNT) return 0;
  for (i = 0; i < req->n_reads; ++i)
    if (req->reads[i] >= CADMUS_REGISTER_COUNT) return 0;
  return 1;
}

int cadmus_udp_encode_request(const cadmus_udp_request* req, uint8_t* buf, size_t cap) {
  size_t len, at;
  unsigned i;
  if (!request_is_valid(req)) return CADMUS_E_ARG;
  len = CADMUS_UDP_REQUEST_HEADER + 3u * req->n_writes + req->n_reads;
  if (cap < len) return CADMUS_E_ARG;
  buf[0] = CADMUS_UDP_MAGIC_0;
  buf[1] = CADMUS_UDP_MAGIC_1;
  buf[2] = CADMUS_UDP_VERSION;
  buf[3] = CADMUS_UDP_TYPE_EXCHANGE;
  put_u32(buf + 4, req->sequence);
  buf[8] = req->n_writes;
  buf[9] = req->n_reads;
  at = CADMUS_UDP_REQUEST_HEADER;
  for (i = 0; i < req->n_writes; ++i, at += 3) {
    buf[at] = req->writes[i].reg;
    put_u16(buf + at + 1, req->writes[i].value);
  }
  for (i = 0; i < req->n_reads; ++i) buf[at++] = req->reads[i];
  return (int)len;
}

/* Magic, version and type: is this a Cadmus reply at all? */
static int check_header(const uint8_t* buf) {
  if (buf[0] != CADMUS_UDP_MAGIC_0 || buf[1] != CADMUS_UDP_MAGIC_1) return CADMUS_E_MAGIC;
  if (buf[2] != CADMUS_UDP_VERSION) return CADMUS_E_VERSION;
  if (buf[3] != CADMUS_UDP_TYPE_REPLY) return CADMUS_E_TYPE;
  return CADMUS_OK;
}

int cadmus_udp_decode_reply(const uint8_t* buf, size_t len, const cadmus_udp_request* req,
                            cadmus_udp_reply* reply) {
  unsigned i, n;
  int rc;
  if (len < CADMUS_UDP_REPLY_HEADER) return CADMUS_E_LENGTH;
  rc = check_header(buf);
  if (rc != CADMUS_OK) return rc;
  n = buf[14];
  if (len != CADMUS_UDP_REPLY_HEADER + 3u * n) return CADMUS_E_LENGTH;
  if (get_u32(buf + 4) != req->sequence) return CADMUS_E_SEQUENCE;
  if (n != req->n_reads) return CADMUS_E_MISMATCH;
  reply->sequence = req->sequence;
  reply->step_index = get_u32(buf + 8);
  reply->status = buf[12];
  reply->refused = buf[13];
  reply->n_reads = (uint8_t)n;
  for (i = 0; i < n; ++i) {
    const uint8_t* read = buf + CADMUS_UDP_REPLY_HEADER + 3u * i;
    if (read[0] != req->reads[i]) return CADMUS_E_MISMATCH;
    reply->reads[i].reg = read[0];
    reply->reads[i].value = get_u16(read + 1);
  }
  return CADMUS_OK;
}

int cadmus_udp_reply_value(const cadmus_udp_reply* reply, uint8_t reg, uint16_t* value) {
  unsigned i;
  for (i = 0; i < reply->n_reads; ++i) {
    if (reply->reads[i].reg == reg) {
      *value = reply->reads[i].value;
      return CADMUS_OK;
    }
  }
  return CADMUS_E_ARG;
}
