/* The reference controller of the satellite-tracking antenna (thesis section 4.3,
 * scenarios/antenna/README.md), written as a course project would write it: one
 * loop that reads the registers, computes two torques and writes them; each
 * torque write set advances the simulation by one sampling period.
 *
 * Per axis, on the antenna side (torques at the antenna shaft, divided by the
 * gear ratio N = 30 for the motor command):
 *   u = Kp e + I + Kd (v_ref - v)                      feedback, PID on the error
 *     + J a_ref + B v_ref + Tc sat(v_ref / v_band)     feed-forward and friction compensation
 * with e the reference minus the antenna angle (azimuth wrapped to (-pi, pi]),
 * v the antenna rate from the encoder, v_ref and a_ref from the reference's
 * differences. J, B and Tc are the plant's values seen at the antenna
 * (listing B.3's constants): J = total inertia x N^2, B = b2 + b1 N^2,
 * Tc = T_c2 + T_c1 N. The gains place the closed loop's three poles at -w:
 * Kd = 3 J w - B, Kp = 3 J w^2, Ki = J w^3, with w chosen from the sampling
 * period (w T = 0.3, at most 80 rad/s: the gears' contact mode is near
 * 480 rad/s and must stay well outside the loop).
 *
 * Registers (scenarios/antenna/antenna_lockstep_pty.yaml):
 *   0, 1   antenna azimuth, elevation: encoder counts, 40,000 per turn, mod 2^16
 *   2, 3   reference azimuth, elevation: signed, 1e-4 rad
 *   4      signal strength: unsigned, 1e-3 V
 *   10, 11 azimuth, elevation motor torque command: signed, 1e-3 N m
 *
 * usage: cadmus_antenna_controller --serial DEVICE [--period S] [--baud B] [--no-feedforward]
 * It ends when the line hangs up (the run is over) and prints how many periods it ran. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cadmus_fw/linux_serial.h"
#include "cadmus_fw/linux_udp.h"
#include "cadmus_fw/protoc16.h"
#include "cadmus_fw/udp_client.h"

#define REG_AZIMUTH 0
#define REG_ELEVATION 1
#define REG_AZIMUTH_REF 2
#define REG_ELEVATION_REF 3
#define REG_SIGNAL 4
#define REG_TORQUE_AZ 10
#define REG_TORQUE_EL 11

#define PI 3.14159265358979323846
#define COUNTS_PER_RAD (40000.0 / (2.0 * PI))
#define ANGLE_SCALE 1e-4  /* rad per count of a reference register */
#define TORQUE_SCALE 1e-3 /* N m per count of a torque register */
#define GEAR_RATIO 30.0
#define TORQUE_LIMIT 30.0 /* N m at the motor */

typedef struct axis {
  /* plant, at the antenna shaft */
  double inertia, viscous, coulomb;
  /* gains */
  double kp, ki, kd;
  /* state */
  int16_t last_count;
  double angle;         /* unwrapped encoder angle, rad */
  double reference;     /* unwrapped reference, rad */
  double rate, reference_rate, reference_accel;
  double integral;
  int wrap_error;       /* azimuth: the shorter way round */
} axis;

static double wrap(double a) {
  while (a > PI) a -= 2.0 * PI;
  while (a <= -PI) a += 2.0 * PI;
  return a;
}

static double clamp(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }

/* total inertia split half to the motor: J_antenna = J_total / 2 x N^2, J_motor = J_total / 2,
 * both seen at the antenna; b1 = b2 (N - 1) / N. */
static void axis_init(axis* a, double total_inertia, double b2, double tc2, double period, int wrap_error) {
  const double n2 = GEAR_RATIO * GEAR_RATIO;
  const double w = fmin(0.3 / period, 80.0);
  memset(a, 0, sizeof *a);
  a->inertia = total_inertia * n2;
  a->viscous = b2 + b2 * (GEAR_RATIO - 1.0) / GEAR_RATIO * n2;
  a->coulomb = tc2 + 0.1 * GEAR_RATIO;
  a->kd = 3.0 * a->inertia * w - a->viscous;
  a->kp = 3.0 * a->inertia * w * w;
  a->ki = a->inertia * w * w * w;
  a->wrap_error = wrap_error;
}

/* First sample: the antenna is where its encoder is; the reference is taken
 * the shorter way round from it. */
static void axis_start(axis* a, int16_t count, double reference) {
  a->last_count = count;
  a->angle = count / COUNTS_PER_RAD;
  a->reference = a->wrap_error ? a->angle + wrap(reference - a->angle) : reference;
}

/* One sample: returns the motor torque command. */
static double axis_update(axis* a, int16_t count, double reference, double period, int feedforward) {
  const double filter = period / (0.01 + period); /* 10 ms low-pass on the differences */
  const int16_t moved = (int16_t)(uint16_t)((uint16_t)count - (uint16_t)a->last_count);
  const double angle = a->angle + moved / COUNTS_PER_RAD;
  const double step = a->wrap_error ? wrap(reference - wrap(a->reference)) : reference - a->reference;
  const double new_rate = (a->reference_rate + filter * (step / period - a->reference_rate));
  double e, u, motor;
  a->rate += filter * ((angle - a->angle) / period - a->rate);
  a->reference_accel += filter * ((new_rate - a->reference_rate) / period - a->reference_accel);
  a->reference_rate = new_rate;
  a->reference += step;
  a->angle = angle;
  a->last_count = count;

  e = a->reference - a->angle;
  u = a->kp * e + a->integral + a->kd * (a->reference_rate - a->rate);
  if (feedforward)
    u += a->inertia * a->reference_accel + a->viscous * a->reference_rate +
         a->coulomb * clamp(a->reference_rate / 0.002, -1.0, 1.0);
  motor = u / GEAR_RATIO;
  /* anti-windup: integrate only while the command is inside its limit, or when the
   * error pulls it back in */
  if (fabs(motor) < TORQUE_LIMIT || (motor > 0) != (e > 0)) a->integral += a->ki * e * period;
  return clamp(motor, -TORQUE_LIMIT, TORQUE_LIMIT);
}

static uint16_t torque_register(double torque) {
  return (uint16_t)(int16_t)lround(clamp(torque / TORQUE_SCALE, -32767.0, 32767.0));
}

/* The link to the simulator, serial (Protoc16) or UDP (one datagram per cycle). */
typedef struct transport {
  int udp;
  cadmus_linux_serial port;
  cadmus_p16 p16;
  cadmus_linux_udp sock;
  cadmus_udp_client client;
} transport;

static const uint8_t sensor_registers[5] = {REG_AZIMUTH, REG_ELEVATION, REG_AZIMUTH_REF,
                                            REG_ELEVATION_REF, REG_SIGNAL};

/* Writes the torques (n_writes 0 on the first cycle), then reads the five sensor
 * registers, which after the writes show the state one period later. Returns 0, or
 * -1 when the run is over (the line hung up, or the reply says it ended). */
static int cycle(transport* t, const uint16_t* torques, int n_writes, uint16_t* sensors) {
  int i;
  if (t->udp) {
    cadmus_udp_request req;
    cadmus_udp_reply reply;
    req.n_writes = (uint8_t)n_writes;
    req.n_reads = 5;
    for (i = 0; i < n_writes; ++i) {
      req.writes[i].reg = (uint8_t)(REG_TORQUE_AZ + i);
      req.writes[i].value = torques[i];
    }
    for (i = 0; i < 5; ++i) req.reads[i] = sensor_registers[i];
    if (cadmus_udp_exchange(&t->client, &req, &reply) != CADMUS_OK || reply.status != CADMUS_UDP_RUNNING)
      return -1;
    for (i = 0; i < 5; ++i) sensors[i] = reply.reads[i].value;
    return 0;
  }
  for (i = 0; i < n_writes; ++i)
    if (cadmus_p16_write(&t->p16, (uint8_t)(REG_TORQUE_AZ + i), torques[i]) != CADMUS_OK) return -1;
  for (i = 0; i < 5; ++i)
    if (cadmus_p16_read(&t->p16, sensor_registers[i], &sensors[i]) != CADMUS_OK) return -1;
  return 0;
}

static int open_transport(transport* t, const char* device, const char* udp, long baud) {
  memset(t, 0, sizeof *t);
  if (udp != NULL) {
    char host[256];
    const char* colon = strrchr(udp, ':');
    size_t n = colon ? (size_t)(colon - udp) : 0;
    if (colon == NULL || n == 0 || n >= sizeof host) {
      fprintf(stderr, "cadmus_antenna_controller: --udp wants HOST:PORT, got '%s'\n", udp);
      return -1;
    }
    memcpy(host, udp, n);
    host[n] = '\0';
    if (cadmus_linux_udp_open(&t->sock, host, (uint16_t)atoi(colon + 1)) != 0) {
      fprintf(stderr, "cadmus_antenna_controller: cannot reach %s: %s\n", udp, strerror(errno));
      return -1;
    }
    t->udp = 1;
    /* 0.5 s per attempt, 4 resends: the simulator answers a resend without a second step */
    cadmus_udp_client_init(&t->client, cadmus_linux_udp_hal(&t->sock), 500, 4, 1);
    return 0;
  }
  if (cadmus_linux_serial_open(&t->port, device, (uint32_t)baud, 'n', 1) != 0) {
    fprintf(stderr, "cadmus_antenna_controller: cannot open %s: %s\n", device, strerror(errno));
    return -1;
  }
  t->p16.hal = cadmus_linux_serial_hal(&t->port);
  t->p16.reply_timeout_ms = 2000;
  return 0;
}

static void close_transport(transport* t) {
  if (t->udp)
    cadmus_linux_udp_close(&t->sock);
  else
    cadmus_linux_serial_close(&t->port);
}

int main(int argc, char** argv) {
  const char *device = NULL, *udp = NULL;
  double period = 0.005;
  long baud = 115200;
  int feedforward = 1, i;
  unsigned long periods = 0;
  transport link;
  axis az, el;
  uint16_t raw[5] = {0, 0, 0, 0, 0}, torques[2] = {0, 0};
  for (i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--serial") == 0 && i + 1 < argc) device = argv[++i];
    else if (strcmp(argv[i], "--udp") == 0 && i + 1 < argc) udp = argv[++i];
    else if (strcmp(argv[i], "--period") == 0 && i + 1 < argc) period = atof(argv[++i]);
    else if (strcmp(argv[i], "--baud") == 0 && i + 1 < argc) baud = atol(argv[++i]);
    else if (strcmp(argv[i], "--no-feedforward") == 0) feedforward = 0;
    else {
      fprintf(stderr, "usage: cadmus_antenna_controller (--serial DEVICE | --udp HOST:PORT) [--period S] "
                      "[--baud B] [--no-feedforward]\n");
      return 2;
    }
  }
  if ((device == NULL) == (udp == NULL) || !(period >= 0.001 && period <= 0.1)) {
    fprintf(stderr, "cadmus_antenna_controller: one of --serial DEVICE or --udp HOST:PORT is required, "
                    "--period in [0.001, 0.1] s\n");
    return 2;
  }
  if (open_transport(&link, device, udp, baud) != 0) return 3;
  /* listing B.3's constants: total inertia, b2, T_c2 per axis */
  axis_init(&az, 0.00017, 0.0026, 36.0, period, 1);
  axis_init(&el, 0.00015, 0.003, 18.0, period, 0);

  if (cycle(&link, torques, 0, raw) == 0) {
    axis_start(&az, (int16_t)raw[REG_AZIMUTH], (int16_t)raw[REG_AZIMUTH_REF] * ANGLE_SCALE);
    axis_start(&el, (int16_t)raw[REG_ELEVATION], (int16_t)raw[REG_ELEVATION_REF] * ANGLE_SCALE);
    do {
      torques[0] = torque_register(axis_update(&az, (int16_t)raw[REG_AZIMUTH],
                                               (int16_t)raw[REG_AZIMUTH_REF] * ANGLE_SCALE, period, feedforward));
      torques[1] = torque_register(axis_update(&el, (int16_t)raw[REG_ELEVATION],
                                               (int16_t)raw[REG_ELEVATION_REF] * ANGLE_SCALE, period, feedforward));
      ++periods;
    } while (cycle(&link, torques, 2, raw) == 0);
  }
  close_transport(&link);
  printf("cadmus_antenna_controller: %lu periods\n", periods);
  return periods > 0 ? 0 : 1;
}
