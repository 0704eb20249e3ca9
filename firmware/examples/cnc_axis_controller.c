/* The 3-axis CNC controller of scenarios/cnc (thesis chapter 6): per axis a PID on the motor
 * angle with velocity, acceleration, friction and (z) weight feed-forward, over Protoc16 in
 * lockstep with Cadmus. Written against the firmware library as a board program would be:
 * only the serial port and the command line are Linux's.
 *
 * Register map (scenarios/cnc/README.md):
 *   0, 1, 2   torque command x, y, z     10-bit, raw 0..1023, (raw - 512) x 0.0625 N m
 *   3, 4, 5   encoder counts x, y, z     10,000 pulses/rev = 40,000 counts/rev, mod 2^16
 *   6, 7, 8   reference counts x, y, z   the tool path's position as the same counts
 *   9, 10, 11 reference speed x, y, z    the tool path's screw speed, signed, 0.01 rad/s
 *
 * Design (per axis, rigid-axis model of thesis eq. 6.5 with Table 6.1's J_eq): three closed-loop
 * poles at s = -w, from J_eq s^3 + kd s^2 + kp s + ki = J_eq (s + w)^3:
 *   kp = 3 J_eq w^2, kd = 3 J_eq w, ki = J_eq w^3, w = 100 rad/s on every axis,
 * which leaves the first contact mode of the backlash model (about 600-900 rad/s) well above
 * the loop. The error's derivative uses the reference speed the path supplies and the encoder's
 * speed (differenced, filtered over 2 ms). Feed-forward, from the same rigid model:
 *   T_ff = J_eq a* + (b |w*|^(2/3) + T_f,eq) sgn(w*) + T_w,
 * a* the difference of w* over one period, T_w = m_z g h / (2 pi eta) on z (weight, eq. 6.13).
 * The command saturates at the motor's stall torque; the integral stops while it does. */
#define _DEFAULT_SOURCE

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cadmus_fw/encoding.h"
#include "cadmus_fw/linux_serial.h"
#include "cadmus_fw/protoc16.h"

#define AXES 3
#define PERIOD_S 0.001
#define COUNTS_PER_REV 40000.0
#define TWO_PI 6.283185307179586
#define RAD_PER_COUNT (TWO_PI / COUNTS_PER_REV)
#define LOOP_POLE_RAD_S 100.0
#define SPEED_FILTER_S 0.002
#define SPEED_SCALE 0.01 /* rad/s per count of the reference-speed registers */
#define TORQUE_OFFSET 512
#define TORQUE_SCALE 0.0625
#define TORQUE_RAW_MAX 1023u /* 10-bit command */

typedef struct axis_plant { /* thesis Table 6.1 */
  const char* name;
  double inertia_eq;  /* J_eq, kg m^2 */
  double friction_eq; /* T_f,eq, N m */
  double weight_nm;   /* the weight's torque at the screw, N m */
  double stall_nm;    /* T_r */
} axis_plant;

/* z: 260 kg x 9.80665 m/s^2 x 0.010 m / (2 pi x 0.95) = 4.272 N m. */
static const axis_plant plants[AXES] = {{"x", 0.00834, 1.435, 0.0, 12.0},
                                        {"y", 0.01737, 1.835, 0.0, 22.0},
                                        {"z", 0.02044, 2.435, 4.272, 30.0}};
static const double viscous = 0.0005; /* b, N m s/rad, exponent 2/3 */

typedef struct axis_state {
  double kp, ki, kd;
  uint16_t last_encoder, last_reference;
  long encoder, reference; /* unwrapped counts */
  double speed;            /* filtered encoder speed, rad/s */
  double last_speed_ref;   /* w* of the previous period */
  double integral;         /* N m */
  int started;
} axis_state;

static double sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

static void design(axis_state* s, const axis_plant* p) {
  const double w = LOOP_POLE_RAD_S;
  memset(s, 0, sizeof *s);
  s->kp = 3.0 * p->inertia_eq * w * w;
  s->kd = 3.0 * p->inertia_eq * w;
  s->ki = p->inertia_eq * w * w * w;
}

/* One period of one axis: the torque command for encoder and reference raw counts and the
 * reference speed w* (rad/s). */
static double control(axis_state* s, const axis_plant* p, uint16_t encoder_raw,
                      uint16_t reference_raw, double speed_ref) {
  double error, speed_error, feed_forward, command, accel_ref;
  const long before = s->encoder;
  if (!s->started) {
    s->last_encoder = encoder_raw;
    s->last_reference = reference_raw;
    s->encoder = (int16_t)encoder_raw; /* both start near 0 counts: within +-2^15 */
    s->reference = (int16_t)reference_raw;
    s->last_speed_ref = speed_ref;
    s->started = 1;
  } else {
    s->encoder += cadmus_counter_difference(encoder_raw, s->last_encoder);
    s->reference += cadmus_counter_difference(reference_raw, s->last_reference);
    s->last_encoder = encoder_raw;
    s->last_reference = reference_raw;
  }
  s->speed += PERIOD_S / (SPEED_FILTER_S + PERIOD_S) *
              ((double)(s->encoder - before) * RAD_PER_COUNT / PERIOD_S - s->speed);
  error = (double)(s->reference - s->encoder) * RAD_PER_COUNT;
  speed_error = speed_ref - s->speed;
  accel_ref = (speed_ref - s->last_speed_ref) / PERIOD_S;
  s->last_speed_ref = speed_ref;
  feed_forward = p->inertia_eq * accel_ref +
                 (viscous * pow(fabs(speed_ref), 2.0 / 3.0) + p->friction_eq) * sign(speed_ref) +
                 p->weight_nm;
  command = s->kp * error + s->kd * speed_error + s->integral + feed_forward;
  /* Integrate only while the command is inside the motor's range, or the error pulls it back. */
  if (fabs(command) < p->stall_nm || sign(error) != sign(command))
    s->integral += s->ki * error * PERIOD_S;
  if (command > p->stall_nm) command = p->stall_nm;
  if (command < -p->stall_nm) command = -p->stall_nm;
  return command;
}

static uint16_t torque_raw(double torque_nm) {
  uint16_t raw = cadmus_encode_unsigned(torque_nm, TORQUE_OFFSET, TORQUE_SCALE, NULL);
  return raw > TORQUE_RAW_MAX ? (uint16_t)TORQUE_RAW_MAX : raw;
}

static const char usage[] =
    "usage: cadmus_cnc_axis_controller --serial DEVICE [--baud B] [--timeout-ms MS]\n"
    "  runs until the simulator stops answering; prints the cycles run\n";

int main(int argc, char** argv) {
  const char* device = NULL;
  unsigned long baud = 115200, timeout_ms = 2000, cycles = 0;
  cadmus_linux_serial port;
  cadmus_p16 link;
  axis_state axes[AXES];
  int i, rc = CADMUS_OK;
  for (i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--serial") == 0 && i + 1 < argc) {
      device = argv[++i];
    } else if (strcmp(argv[i], "--baud") == 0 && i + 1 < argc) {
      baud = strtoul(argv[++i], NULL, 10);
    } else if (strcmp(argv[i], "--timeout-ms") == 0 && i + 1 < argc) {
      timeout_ms = strtoul(argv[++i], NULL, 10);
    } else {
      fputs(usage, stderr);
      return 2;
    }
  }
  if (device == NULL) {
    fputs(usage, stderr);
    return 2;
  }
  if (cadmus_linux_serial_open(&port, device, (uint32_t)baud, 'n', 1) != 0) {
    fprintf(stderr, "cannot open serial device '%s' at %lu baud: %s\n", device, baud,
            strerror(errno));
    return 3;
  }
  link.hal = cadmus_linux_serial_hal(&port);
  link.reply_timeout_ms = (uint32_t)timeout_ms;
  for (i = 0; i < AXES; ++i) design(&axes[i], &plants[i]);

  for (;;) {
    uint16_t regs[12];
    int a;
    for (a = 3; a < 12 && rc == CADMUS_OK; ++a) rc = cadmus_p16_read(&link, (uint8_t)a, &regs[a]);
    if (rc != CADMUS_OK) break; /* the run is over (or the simulator is gone) */
    for (a = 0; a < AXES && rc == CADMUS_OK; ++a) {
      const double speed_ref = cadmus_decode_signed(regs[9 + a], SPEED_SCALE);
      const double torque = control(&axes[a], &plants[a], regs[3 + a], regs[6 + a], speed_ref);
      rc = cadmus_p16_write(&link, (uint8_t)a, torque_raw(torque));
    }
    if (rc != CADMUS_OK) break;
    ++cycles;
  }
  cadmus_linux_serial_close(&port);
  /* On a serial line the simulator ends a run by hanging up: the read that
   * fails then is the run's end, not a fault. */
  printf("cycles: %lu\nstop: %s\n", cycles,
         rc == CADMUS_E_IO ? "the line hung up (the run is over)" : cadmus_status_text(rc));
  return cycles > 0 ? 0 : 3;
}
