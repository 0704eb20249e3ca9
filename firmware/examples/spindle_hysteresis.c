/* Hysteresis (bang-bang) speed control of the spindle (thesis section 5.3), over
 * the 10-bit PWM registers of scenarios/spindle/scenario_hysteresis.yaml.
 *
 * Full torque up while the speed is more than H below the reference, full torque down
 * while it is more than H above, and the last choice in between: a relay with a band.
 * H = 2 counts = 3.07 rad/s (29 rpm): with a band narrower than the encoder's 1.53 rad/s
 * step the relay would switch on measurement noise alone. The price of the simplest
 * law is the torque: it is always +-35 N m, and the speed ripples inside the band. */
#include "spindle_loop.h"

#define BAND (2.0 * SPINDLE_SPEED_PER_COUNT)

typedef struct hysteresis {
  double torque; /* the relay's state: the last command */
} hysteresis;

static double hysteresis_law(void* state, const spindle_sample* m) {
  hysteresis* c = (hysteresis*)state;
  const double e = m->reference - m->speed;
  if (e > BAND) c->torque = SPINDLE_TORQUE_MAX;
  else if (e < -BAND) c->torque = SPINDLE_TORQUE_MIN;
  return c->torque;
}

int main(int argc, char** argv) {
  static hysteresis state;
  return spindle_run(argc, argv, "cadmus_spindle_hysteresis", hysteresis_law, &state);
}
