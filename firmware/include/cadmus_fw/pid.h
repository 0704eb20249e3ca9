/* A discrete PID controller for one axis: derivative on measurement with an optional
 * first-order filter, output limits with anti-windup by clamping (docs/firmware.md "PID"). */
#ifndef CADMUS_FW_PID_H
#define CADMUS_FW_PID_H

#include "cadmus_fw/common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct cadmus_pid_params {
  double kp;                  /* output units per error unit */
  double ki;                  /* output units per (error unit x s) */
  double kd;                  /* output units per (error unit / s) */
  double sample_time_s;       /* T, the sampling period; > 0 */
  double derivative_filter_s; /* Tf, the derivative filter's time constant; 0 = none */
  double out_min;             /* the output's limits; out_min < out_max, may be infinite */
  double out_max;
} cadmus_pid_params;

typedef struct cadmus_pid {
  cadmus_pid_params p;
  double integral;         /* I, in output units */
  double derivative;       /* the filtered d(measurement)/dt, measurement units per s */
  double last_measurement; /* y of the previous update */
  int started;             /* 0 until the first update */
} cadmus_pid;

/* Checks the parameters (finite gains, T > 0, Tf >= 0, out_min < out_max) and resets
 * the state. Returns CADMUS_OK or CADMUS_E_ARG (pid is then unusable). */
int cadmus_pid_init(cadmus_pid* pid, const cadmus_pid_params* params);

/* Clears the integral, the derivative and the memory of the last measurement. */
void cadmus_pid_reset(cadmus_pid* pid);

/* One sample: returns the command for setpoint r and measurement y. With e = r - y,
 * d = (y - y_prev) / T (0 on the first update), D = D + T / (Tf + T) (d - D),
 * I' = I + ki T e, u' = kp e + I' - kd D: I takes I' unless u' is beyond a limit and
 * ki e pushes further that way; then u = clamp(kp e + I - kd D, out_min, out_max).
 * Pure computation: no allocation, no I/O. */
double cadmus_pid_update(cadmus_pid* pid, double setpoint, double measurement);

#ifdef __cplusplus
}
#endif

#endif
