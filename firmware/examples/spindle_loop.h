/* The spindle speed loop of scenarios/spindle (thesis chapter 5): the register map, the
 * speed reference, and a lockstep cycle over Protoc16 that calls a control law.
 * Shared by the spindle example controllers; see scenarios/spindle/README.md. */
#ifndef SPINDLE_LOOP_H
#define SPINDLE_LOOP_H

#include <stdint.h>

/* Register 0: the torque command, 10-bit PWM, (raw - 512) x 35/512 N m.
 * Register 1: the encoder's counts per period, 10-bit PWM, raw - 512 counts. */
#define SPINDLE_TORQUE_REGISTER 0u
#define SPINDLE_SPEED_REGISTER 1u
#define SPINDLE_PWM_OFFSET 512
#define SPINDLE_TORQUE_PER_COUNT (35.0 / 512.0) /* N m */
#define SPINDLE_TORQUE_MAX (511.0 * SPINDLE_TORQUE_PER_COUNT) /* raw 1023: 34.93 N m */
#define SPINDLE_TORQUE_MIN (-35.0)                             /* raw 0 */
#define SPINDLE_PERIOD_S 0.001
#define SPINDLE_COUNTS_PER_REV 4096.0 /* 1024 lines x 4 edges */
#define SPINDLE_PI 3.14159265358979323846
/* One count in one period, as a speed: 2 pi / (4096 x 1 ms) = 1.534 rad/s (14.6 rpm). */
#define SPINDLE_SPEED_PER_COUNT (2.0 * SPINDLE_PI / (SPINDLE_COUNTS_PER_REV * SPINDLE_PERIOD_S))
/* The reference: 0 rising at 100 rad/s^2 to 1200 rpm, then constant (thesis 5.3). */
#define SPINDLE_RAMP_SLOPE 100.0
#define SPINDLE_RAMP_FINAL (1200.0 * 2.0 * SPINDLE_PI / 60.0)

/* What a control law sees each cycle, in SI units. */
typedef struct spindle_sample {
  uint32_t cycle;
  double reference;       /* rad/s at this cycle */
  double reference_slope; /* rad/s^2: how the reference moves over this cycle */
  double speed;           /* rad/s, measured: the last period's counts */
} spindle_sample;

/* A control law: the torque command [N m] for this sample; state is the law's own. */
typedef double (*spindle_law)(void* state, const spindle_sample* sample);

/* Parses "--serial DEVICE [--cycles N]", opens the line at 115200 8N1, and runs the
 * lockstep cycle until the simulator stops answering or N cycles are done. Prints the
 * cycles run; returns the process exit status (0 when at least one cycle ran). */
int spindle_run(int argc, char** argv, const char* name, spindle_law law, void* state);

/* x limited to the torque the command register can carry. */
double spindle_clamp_torque(double torque);

#endif
