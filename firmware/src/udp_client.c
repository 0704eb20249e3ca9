/* UDP exchange with resends (see cadmus_fw/udp_client.h). A resend repeats the same
 * bytes, sequence number included, so the simulator answers it without a second step. */
#include "cadmus_fw/udp_client.h"

void cadmus_udp_client_init(cadmus_udp_client* client, cadmus_udp_hal hal, uint32_t timeout_ms,
                            uint8_t retries, uint32_t first_sequence) {
  client->hal = hal;
  client->timeout_ms = timeout_ms;
  client->retries = retries;
  client->next_sequence = first_sequence == 0u ? 1u : first_sequence;
  client->resends = 0;
  client->discarded = 0;
}

static uint32_t take_sequence(cadmus_udp_client* client) {
  uint32_t sequence = client->next_sequence++;
  if (client->next_sequence == 0u) client->next_sequence = 1u; /* 0 is never sent */
  return sequence;
}

/* Waits for the reply to req, skipping up to CADMUS_UDP_MAX_DISCARDS unusable
 * datagrams. Returns CADMUS_OK, CADMUS_E_TIMEOUT (resend) or CADMUS_E_IO. */
static int await_reply(cadmus_udp_client* client, const cadmus_udp_request* req,
                       cadmus_udp_reply* reply) {
  uint8_t buf[CADMUS_UDP_REPLY_MAX + 1]; /* one spare byte shows an over-long reply */
  unsigned skipped;
  for (skipped = 0; skipped <= CADMUS_UDP_MAX_DISCARDS; ++skipped) {
    int n = (*client->hal.recv)(client->hal.ctx, buf, sizeof buf, client->timeout_ms);
    if (n == CADMUS_E_TIMEOUT) return CADMUS_E_TIMEOUT;
    if (n < 0) return CADMUS_E_IO;
    if (cadmus_udp_decode_reply(buf, (size_t)n, req, reply) == CADMUS_OK) return CADMUS_OK;
    ++client->discarded;
  }
  return CADMUS_E_TIMEOUT;
}

int cadmus_udp_exchange(cadmus_udp_client* client, cadmus_udp_request* req,
                        cadmus_udp_reply* reply) {
  uint8_t buf[CADMUS_UDP_REQUEST_MAX];
  unsigned attempt;
  int len;
  req->sequence = take_sequence(client);
  len = cadmus_udp_encode_request(req, buf, sizeof buf);
  if (len < 0) return len;
  for (attempt = 0; attempt <= client->retries; ++attempt) {
    int rc;
    if (attempt > 0) ++client->resends;
    if ((*client->hal.send)(client->hal.ctx, buf, (size_t)len) < 0) return CADMUS_E_IO;
    rc = await_reply(client, req, reply);
    if (rc != CADMUS_E_TIMEOUT) return rc;
  }
  return CADMUS_E_TIMEOUT;
}
