/* Discrete PID (see cadmus_fw/pid.h). The integral uses the current error (backward
 * rectangle); the derivative acts on the measurement so a setpoint step gives no kick. */
#include "cadmus_fw/pid.h"

/* True for a finite double: NaN fails x == x, infinities fail x - x == 0. */
static int is_finite(double x) { return x == x && x - x == 0.0; }

int cadmus_pid_init(cadmus_pid* pid, const cadmus_pid_params* params) {
  const cadmus_pid_params* p = params;
  if (!is_finite(p->kp) || !is_finite(p->ki) || !is_finite(p->kd)) return CADMUS_E_ARG;
  if (!is_finite(p->sample_time_s) || p->sample_time_s <= 0.0) return CADMUS_E_ARG;
  if (!is_finite(p->derivative_filter_s) || p->derivative_filter_s < 0.0) return CADMUS_E_ARG;
  if (p->out_min != p->out_min || p->out_max != p->out_max || !(p->out_min < p->out_max))
    return CADMUS_E_ARG;
  pid->p = *params;
  cadmus_pid_reset(pid);
  return CADMUS_OK;
}

void cadmus_pid_reset(cadmus_pid* pid) {
  pid->integral = 0.0;
  pid->derivative = 0.0;
  pid->last_measurement = 0.0;
  pid->started = 0;
}

static double clamp(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }

/* The filtered derivative of the measurement, updated with this sample. */
static double measurement_rate(cadmus_pid* pid, double measurement) {
  const double t = pid->p.sample_time_s;
  double raw = pid->started ? (measurement - pid->last_measurement) / t : 0.0;
  pid->derivative += t / (pid->p.derivative_filter_s + t) * (raw - pid->derivative);
  return pid->derivative;
}

double cadmus_pid_update(cadmus_pid* pid, double setpoint, double measurement) {
  const double e = setpoint - measurement;
  const double increment = pid->p.ki * pid->p.sample_time_s * e;
  const double d = measurement_rate(pid, measurement);
  const double fixed = pid->p.kp * e - pid->p.kd * d;
  const double trial = fixed + pid->integral + increment;
  /* Clamping anti-windup: stop integrating while the output is beyond a limit and
   * the increment would push it further out. */
  const int winding_up =
      (trial > pid->p.out_max && increment > 0.0) || (trial < pid->p.out_min && increment < 0.0);
  if (!winding_up) pid->integral += increment;
  pid->last_measurement = measurement;
  pid->started = 1;
  return clamp(fixed + pid->integral, pid->p.out_min, pid->p.out_max);
}
