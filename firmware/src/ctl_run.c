/* The controller cycle over a link (see cadmus_fw/ctl_run.h). Both loops keep one rule:
 * the commands of cycle k are computed from the sensors read after step k, and writing
 * them makes the simulator take step k + 1. */
#include "cadmus_fw/ctl_run.h"

#include <string.h>

int cadmus_ctl_serial_read(const cadmus_ctl* ctl, const cadmus_p16* link, uint16_t* regs) {
  unsigned i;
  for (i = 0; i < ctl->n_reads; ++i) {
    int rc = cadmus_p16_read(link, ctl->reads[i], &regs[ctl->reads[i]]);
    if (rc != CADMUS_OK) return rc;
  }
  return CADMUS_OK;
}

int cadmus_ctl_serial_write(const cadmus_ctl* ctl, const cadmus_p16* link, const uint16_t* regs) {
  unsigned i;
  for (i = 0; i < ctl->n_writes; ++i) {
    int rc = cadmus_p16_write(link, ctl->writes[i], regs[ctl->writes[i]]);
    if (rc != CADMUS_OK) return rc;
  }
  return CADMUS_OK;
}

void cadmus_ctl_udp_request(const cadmus_ctl* ctl, const uint16_t* commands,
                            cadmus_udp_request* req) {
  unsigned i;
  req->n_writes = commands != NULL ? ctl->n_writes : 0u;
  for (i = 0; i < req->n_writes; ++i) {
    req->writes[i].reg = ctl->writes[i];
    req->writes[i].value = commands[ctl->writes[i]];
  }
  req->n_reads = ctl->n_reads;
  memcpy(req->reads, ctl->reads, ctl->n_reads);
}

void cadmus_ctl_udp_sensors(const cadmus_udp_reply* reply, uint16_t* regs) {
  unsigned i;
  for (i = 0; i < reply->n_reads; ++i) regs[reply->reads[i].reg] = reply->reads[i].value;
}

static void start_result(cadmus_ctl_run_result* r) {
  memset(r, 0, sizeof *r);
  r->stop = CADMUS_STOP_CYCLE_LIMIT;
}

static void stop_on(cadmus_ctl_run_result* r, int status) {
  r->status = status;
  r->stop = status == CADMUS_E_TIMEOUT ? CADMUS_STOP_NO_ANSWER : CADMUS_STOP_LINK_ERROR;
}

/* One computation: u_k from y_k, then the observer sees it. */
static void compute(cadmus_ctl* ctl, const uint16_t* sensors, uint16_t* commands,
                    cadmus_ctl_observer observer, void* observer_ctx) {
  const uint32_t k = ctl->cycle;
  cadmus_ctl_cycle(ctl, sensors, commands);
  if (observer != NULL) observer(observer_ctx, ctl, k);
}

void cadmus_ctl_run_serial(cadmus_ctl* ctl, const cadmus_p16* link, uint32_t max_cycles,
                           cadmus_ctl_observer observer, void* observer_ctx,
                           cadmus_ctl_run_result* result) {
  uint16_t sensors[CADMUS_REGISTER_COUNT] = {0};
  uint16_t commands[CADMUS_REGISTER_COUNT] = {0};
  int rc;
  start_result(result);
  rc = cadmus_ctl_serial_read(ctl, link, sensors); /* y_0: no step has happened yet */
  if (rc != CADMUS_OK) {
    stop_on(result, rc);
    return;
  }
  result->started = 1;
  while (max_cycles == 0u || result->cycles < max_cycles) {
    compute(ctl, sensors, commands, observer, observer_ctx);
    rc = cadmus_ctl_serial_write(ctl, link, commands); /* the last write steps k -> k+1 */
    if (rc == CADMUS_OK) rc = cadmus_ctl_serial_read(ctl, link, sensors); /* y_{k+1} */
    if (rc != CADMUS_OK) {
      stop_on(result, rc);
      return;
    }
    ++result->cycles;
  }
}

/* Book-keeping of one reply; returns 1 when the run has ended. */
static int note_reply(cadmus_ctl_run_result* r, const cadmus_udp_reply* reply) {
  r->last_step = reply->step_index;
  r->refused += reply->refused;
  if (reply->status == CADMUS_UDP_STALLED) ++r->stalled;
  if (reply->status == CADMUS_UDP_FINISHED) {
    r->stop = CADMUS_STOP_FINISHED;
    return 1;
  }
  return 0;
}

void cadmus_ctl_run_udp(cadmus_ctl* ctl, cadmus_udp_client* client, uint32_t max_cycles,
                        cadmus_ctl_observer observer, void* observer_ctx,
                        cadmus_ctl_run_result* result) {
  uint16_t sensors[CADMUS_REGISTER_COUNT] = {0};
  uint16_t commands[CADMUS_REGISTER_COUNT] = {0};
  cadmus_udp_request req;
  cadmus_udp_reply reply;
  int rc;
  start_result(result);
  cadmus_ctl_udp_request(ctl, NULL, &req); /* reads only: y_0, no step */
  rc = cadmus_udp_exchange(client, &req, &reply);
  if (rc != CADMUS_OK) {
    stop_on(result, rc);
    return;
  }
  result->started = 1;
  result->first_step = reply.step_index;
  cadmus_ctl_udp_sensors(&reply, sensors);
  if (note_reply(result, &reply)) return;
  while (max_cycles == 0u || result->cycles < max_cycles) {
    compute(ctl, sensors, commands, observer, observer_ctx);
    cadmus_ctl_udp_request(ctl, commands, &req); /* u_k's writes, then y_{k+1}'s reads */
    rc = cadmus_udp_exchange(client, &req, &reply);
    if (rc != CADMUS_OK) {
      stop_on(result, rc);
      return;
    }
    ++result->cycles;
    cadmus_ctl_udp_sensors(&reply, sensors);
    /* A reply saying the run is over carries no new step: only a running one must advance. */
    if (reply.status == CADMUS_UDP_RUNNING &&
        reply.step_index != result->first_step + result->cycles)
      ++result->step_mismatches;
    if (note_reply(result, &reply)) return;
  }
}
