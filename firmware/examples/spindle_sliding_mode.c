/* Sliding-mode speed control of the spindle (thesis section 5.3), over the
 * 10-bit PWM registers of scenarios/spindle/scenario_sliding_mode.yaml.
 *
 * Plant: J w' = T - b w - T_d with J = 0.07 kg m^2, b = 0.008 N m s/rad, |T| <= 35 N m,
 * |T_d| <= 10 N m. Tracking error e = r - w, sliding surface s = e + lambda * int(e) dt.
 * On s = 0 the error decays as e' = -lambda e, and the integral takes up the mean of the
 * cutting load so that the error is centred on zero.
 *
 * Control: T = J (r' + lambda e) + b w + K sat(s / phi). The first two terms cancel the
 * known dynamics (the equivalent control), so s' = -(K/J) sat(s/phi) + T_d/J: with
 * K = 20 N m > max |T_d| = 10 N m every trajectory reaches the boundary layer |s| <= phi
 * and stays there whatever the load does. On the ramp J r' + b w is at most
 * 7 + 1 = 8 N m, so K = 20 keeps the command inside the 35 N m limit (8 + 20 < 35).
 *
 * Boundary layer: a plain sign(s) would switch 40 N m every period on a speed that
 * the encoder resolves only to 1.53 rad/s per count. Inside |s| <= phi = 4.6 rad/s
 * (three counts) the law is linear with gain J lambda + K/phi = 5.0 N m per rad/s, so
 * one count of measurement noise moves the torque by 7.7 N m instead of 40; the error's
 * pole 1 - T (lambda + K / (J phi)) = 0.93 per 1 ms period is well inside the unit
 * circle. lambda = 10 1/s (100 ms) is slower than the layer's 16 ms (J phi / K) so the
 * two do not fight.
 * The integral stops while the command is at a limit (anti-windup). */
#include "spindle_loop.h"

#define J_EQ 0.07
#define B_EQ 0.008
#define K_SWITCH 20.0
#define PHI (3.0 * SPINDLE_SPEED_PER_COUNT)
#define LAMBDA 10.0

typedef struct sliding_mode {
  double integral; /* int(e) dt, rad */
} sliding_mode;

static double saturate(double x) {
  if (x > 1.0) return 1.0;
  if (x < -1.0) return -1.0;
  return x;
}

static double sliding_mode_law(void* state, const spindle_sample* m) {
  sliding_mode* c = (sliding_mode*)state;
  const double e = m->reference - m->speed;
  const double integral = c->integral + e * SPINDLE_PERIOD_S;
  const double s = e + LAMBDA * integral;
  const double torque = J_EQ * (m->reference_slope + LAMBDA * e) + B_EQ * m->speed +
                        K_SWITCH * saturate(s / PHI);
  const double limited = spindle_clamp_torque(torque);
  /* Keep the integral unless the limit holds the torque and e pushes further into it. */
  if (limited == torque || (torque > limited) != (e > 0.0)) c->integral = integral;
  return limited;
}

int main(int argc, char** argv) {
  static sliding_mode state;
  return spindle_run(argc, argv, "cadmus_spindle_sliding_mode", sliding_mode_law, &state);
}
