/* The controller cycle over a link: lockstep loops that read sensors, call the control
 * law and write commands over Protoc16 or UDP (docs/firmware.md "Cycle"; thesis section 4.3.5). */
#ifndef CADMUS_FW_CTL_RUN_H
#define CADMUS_FW_CTL_RUN_H

#include <stdint.h>

#include "cadmus_fw/controller.h"
#include "cadmus_fw/protoc16.h"
#include "cadmus_fw/udp_client.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads every register in ctl->reads into regs[]. */
int cadmus_ctl_serial_read(const cadmus_ctl* ctl, const cadmus_p16* link, uint16_t* regs);

/* Writes the registers in ctl->writes from regs[], in order; the last completes the set. */
int cadmus_ctl_serial_write(const cadmus_ctl* ctl, const cadmus_p16* link, const uint16_t* regs);

/* Fills req: the writes from commands[] (none when commands is NULL), then ctl->reads. */
void cadmus_ctl_udp_request(const cadmus_ctl* ctl, const uint16_t* commands,
                            cadmus_udp_request* req);

/* Copies a reply's reads into regs[] by register. */
void cadmus_ctl_udp_sensors(const cadmus_udp_reply* reply, uint16_t* regs);

typedef enum cadmus_ctl_stop {
  CADMUS_STOP_CYCLE_LIMIT = 0, /* max_cycles done */
  CADMUS_STOP_NO_ANSWER = 1,   /* a read (serial) or every attempt (UDP) timed out */
  CADMUS_STOP_LINK_ERROR = 2,  /* the HAL reported an error (the device went away) */
  CADMUS_STOP_FINISHED = 3     /* a UDP reply said the run has ended */
} cadmus_ctl_stop;

typedef struct cadmus_ctl_run_result {
  uint32_t cycles; /* cycles whose commands were sent and whose answer came back */
  cadmus_ctl_stop stop;
  int status;               /* the status code behind NO_ANSWER or LINK_ERROR */
  int started;              /* 0: the first sensor read went unanswered */
  uint32_t first_step;      /* UDP: the step index of the first reply */
  uint32_t last_step;       /* UDP: the step index of the last reply */
  uint32_t step_mismatches; /* UDP: replies whose step index was not first_step + cycles */
  uint32_t refused;         /* UDP: refused writes and reads, summed over the replies */
  uint32_t stalled;         /* UDP: replies with status "stalled" */
} cadmus_ctl_run_result;

/* Called after each cycle's computation, before its commands are sent; k is the cycle
 * just computed (ctl->last holds its values). */
typedef void (*cadmus_ctl_observer)(void* ctx, const cadmus_ctl* ctl, uint32_t k);

/* Serial lockstep loop: read the sensors once (y_0); then each cycle k computes u_k
 * from y_k, writes it (the last write makes the simulator step) and reads y_{k+1}.
 * Runs until max_cycles (0 = no limit) or the first failure. */
void cadmus_ctl_run_serial(cadmus_ctl* ctl, const cadmus_p16* link, uint32_t max_cycles,
                           cadmus_ctl_observer observer, void* observer_ctx,
                           cadmus_ctl_run_result* result);

/* UDP lockstep loop: one exchange of reads only (y_0, no step); then each cycle k one
 * exchange carrying u_k's writes and the reads of y_{k+1}. Stops as the serial loop
 * does, or after a reply whose status is finished. */
void cadmus_ctl_run_udp(cadmus_ctl* ctl, cadmus_udp_client* client, uint32_t max_cycles,
                        cadmus_ctl_observer observer, void* observer_ctx,
                        cadmus_ctl_run_result* result);

#ifdef __cplusplus
}
#endif

#endif
