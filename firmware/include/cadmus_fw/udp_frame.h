/* The UDP framing's two datagrams: build an exchange request, decode and validate a reply.
 * Implements docs/protocols.md "UDP framing" (the project's own), big-endian throughout. */
#ifndef CADMUS_FW_UDP_FRAME_H
#define CADMUS_FW_UDP_FRAME_H

#include <stddef.h>
#include <stdint.h>

#include "cadmus_fw/common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CADMUS_UDP_MAGIC_0 0x43u /* 'C' */
#define CADMUS_UDP_MAGIC_1 0x44u /* 'D' */
#define CADMUS_UDP_VERSION 1u
#define CADMUS_UDP_TYPE_EXCHANGE 0x01u
#define CADMUS_UDP_TYPE_REPLY 0x81u
#define CADMUS_UDP_REQUEST_HEADER 10u
#define CADMUS_UDP_REPLY_HEADER 15u
/* The largest datagrams: 26 writes and 26 reads; 26 reads. */
#define CADMUS_UDP_REQUEST_MAX (CADMUS_UDP_REQUEST_HEADER + 4u * CADMUS_REGISTER_COUNT)
#define CADMUS_UDP_REPLY_MAX (CADMUS_UDP_REPLY_HEADER + 3u * CADMUS_REGISTER_COUNT)

/* The reply's status byte. */
enum { CADMUS_UDP_RUNNING = 0, CADMUS_UDP_FINISHED = 1, CADMUS_UDP_STALLED = 2 };

typedef struct cadmus_reg_value {
  uint8_t reg;
  uint16_t value;
} cadmus_reg_value;

/* Writes are applied in order, then (in lockstep) one step may happen, then the reads. */
typedef struct cadmus_udp_request {
  uint32_t sequence; /* echoed by the reply; a resend keeps it */
  uint8_t n_writes;  /* 0 .. 26 */
  uint8_t n_reads;   /* 0 .. 26 */
  cadmus_reg_value writes[CADMUS_REGISTER_COUNT];
  uint8_t reads[CADMUS_REGISTER_COUNT];
} cadmus_udp_request;

typedef struct cadmus_udp_reply {
  uint32_t sequence;
  uint32_t step_index; /* steps simulated so far, modulo 2^32 */
  uint8_t status;      /* CADMUS_UDP_RUNNING, _FINISHED or _STALLED */
  uint8_t refused;     /* how many of the request's writes and reads were refused */
  uint8_t n_reads;
  cadmus_reg_value reads[CADMUS_REGISTER_COUNT]; /* in the request's order; 0 if refused */
} cadmus_udp_reply;

/* Encodes req into buf (10 + 3 W + R bytes). Returns that length, or CADMUS_E_ARG when
 * a count exceeds 26, a register id exceeds 25 or cap is too small. */
int cadmus_udp_encode_request(const cadmus_udp_request* req, uint8_t* buf, size_t cap);

/* Decodes a reply of len bytes and checks, in this order: length at least 15 (else
 * CADMUS_E_LENGTH), magic, version, type, length exactly 15 + 3 R, the sequence number
 * against req (CADMUS_E_SEQUENCE), then R and every read's register id against req
 * (CADMUS_E_MISMATCH). On CADMUS_OK *reply holds the fields; otherwise it is undefined. */
int cadmus_udp_decode_reply(const uint8_t* buf, size_t len, const cadmus_udp_request* req,
                            cadmus_udp_reply* reply);

/* The value a reply read for register reg, or CADMUS_E_ARG if the reply did not read it. */
int cadmus_udp_reply_value(const cadmus_udp_reply* reply, uint8_t reg, uint16_t* value);

#ifdef __cplusplus
}
#endif

#endif
