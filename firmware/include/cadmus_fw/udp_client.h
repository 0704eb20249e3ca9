/* The UDP exchange: send one request, wait for its reply, resend with the same sequence
 * number on a timeout. Implements the retry rule of docs/protocols.md "UDP framing". */
#ifndef CADMUS_FW_UDP_CLIENT_H
#define CADMUS_FW_UDP_CLIENT_H

#include <stdint.h>

#include "cadmus_fw/common.h"
#include "cadmus_fw/hal.h"
#include "cadmus_fw/udp_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How many unusable datagrams (stale sequence, malformed) one attempt skips before it
 * counts as failed and the request is sent again. Bounds an attempt without a clock:
 * it waits at most (1 + CADMUS_UDP_MAX_DISCARDS) x timeout_ms. */
#define CADMUS_UDP_MAX_DISCARDS 4u

typedef struct cadmus_udp_client {
  cadmus_udp_hal hal;
  uint32_t timeout_ms;    /* the wait for a reply, per attempt */
  uint8_t retries;        /* resends after the first attempt */
  uint32_t next_sequence; /* the sequence number of the next exchange; never 0 */
  uint32_t resends;       /* requests sent again after a timeout, since init */
  uint32_t discarded;     /* replies dropped as stale or malformed, since init */
} cadmus_udp_client;

/* Sets up a client. first_sequence 0 is taken as 1: sequence 0 is never sent, so a
 * simulator that starts with "last answered = 0" cannot mistake the first request
 * for a resend. */
void cadmus_udp_client_init(cadmus_udp_client* client, cadmus_udp_hal hal, uint32_t timeout_ms,
                            uint8_t retries, uint32_t first_sequence);

/* Gives req the next sequence number, sends it and waits for the matching reply,
 * resending the identical datagram up to client->retries times. Replies with another
 * sequence number or malformed ones are skipped and counted. Returns CADMUS_OK with
 * *reply filled, CADMUS_E_TIMEOUT when every attempt went unanswered, CADMUS_E_ARG
 * for a request that cannot be encoded, or CADMUS_E_IO. No floating point. */
int cadmus_udp_exchange(cadmus_udp_client* client, cadmus_udp_request* req,
                        cadmus_udp_reply* reply);

#ifdef __cplusplus
}
#endif

#endif
