/* The spindle examples' lockstep cycle over Protoc16 (docs/firmware.md "Cycle"). */
#define _DEFAULT_SOURCE

#include "spindle_loop.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cadmus_fw/encoding.h"
#include "cadmus_fw/linux_serial.h"
#include "cadmus_fw/protoc16.h"

double spindle_clamp_torque(double torque) {
  if (torque > SPINDLE_TORQUE_MAX) return SPINDLE_TORQUE_MAX;
  if (torque < SPINDLE_TORQUE_MIN) return SPINDLE_TORQUE_MIN;
  return torque;
}

static double reference_at(uint32_t cycle) {
  const double r = SPINDLE_RAMP_SLOPE * SPINDLE_PERIOD_S * (double)cycle;
  return r < SPINDLE_RAMP_FINAL ? r : SPINDLE_RAMP_FINAL;
}

static int read_speed(const cadmus_p16* link, double* speed) {
  uint16_t raw = 0;
  const int rc = cadmus_p16_read(link, SPINDLE_SPEED_REGISTER, &raw);
  if (rc == CADMUS_OK)
    *speed = cadmus_decode_unsigned(raw, SPINDLE_PWM_OFFSET, SPINDLE_SPEED_PER_COUNT);
  return rc;
}

/* y_0 is read first; then each cycle computes u_k from y_k, writes it (the simulator
 * steps) and reads y_{k+1}: the order of cadmus_ctl_run_serial. */
static uint32_t run_cycles(const cadmus_p16* link, uint32_t max_cycles, spindle_law law,
                           void* state) {
  spindle_sample s;
  uint32_t k = 0;
  if (read_speed(link, &s.speed) != CADMUS_OK) return 0;
  while (max_cycles == 0u || k < max_cycles) {
    double torque;
    s.cycle = k;
    s.reference = reference_at(k);
    s.reference_slope = (reference_at(k + 1u) - s.reference) / SPINDLE_PERIOD_S;
    torque = spindle_clamp_torque(law(state, &s));
    if (cadmus_p16_write(link, SPINDLE_TORQUE_REGISTER,
                         cadmus_encode_unsigned(torque, SPINDLE_PWM_OFFSET,
                                                SPINDLE_TORQUE_PER_COUNT, NULL)) != CADMUS_OK)
      break;
    ++k;
    if (read_speed(link, &s.speed) != CADMUS_OK) break;
  }
  return k;
}

int spindle_run(int argc, char** argv, const char* name, spindle_law law, void* state) {
  const char* device = NULL;
  unsigned long cycles = 0;
  cadmus_linux_serial port;
  cadmus_p16 link;
  uint32_t done;
  int i;
  for (i = 1; i + 1 < argc; i += 2) {
    if (strcmp(argv[i], "--serial") == 0) device = argv[i + 1];
    else if (strcmp(argv[i], "--cycles") == 0) cycles = strtoul(argv[i + 1], NULL, 10);
    else break;
  }
  if (device == NULL || i != argc) {
    fprintf(stderr, "usage: %s --serial DEVICE [--cycles N]\n", name);
    return 2;
  }
  if (cadmus_linux_serial_open(&port, device, 115200u, 'n', 1u) != 0) {
    fprintf(stderr, "%s: cannot open serial device '%s': %s\n", name, device, strerror(errno));
    return 3;
  }
  link.hal = cadmus_linux_serial_hal(&port);
  link.reply_timeout_ms = 2000u;
  done = run_cycles(&link, (uint32_t)cycles, law, state);
  cadmus_linux_serial_close(&port);
  printf("cycles: %lu\n", (unsigned long)done);
  if (done == 0u) fprintf(stderr, "%s: no answer from '%s'\n", name, device);
  return done > 0u ? 0 : 3;
}
