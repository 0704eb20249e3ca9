/* A ball dropped from h0 = 1 m: h' = v, v' = -g; when h falls to 0 it bounces
 * with v = -e v. Between bounces the motion is a parabola, which RK4 follows
 * exactly, so the located bounce times can be held to the event tolerance.
 * bounces counts them and t_bounce is the time of the last. */
#include <math.h>

#include "test_model.h"

const char* const MODEL_NAME = "bouncing_ball";
const char* const MODEL_TOKEN = "{cadmus-test-bouncing-ball-1}";
enum { TIME, H, V, DER_H, DER_V, G, E, BOUNCES, T_BOUNCE, RESTING };
const VarDef VARS[] = {
    {"time", T_REAL, C_INDEPENDENT, V_CONTINUOUS, 0, 0, 1, 0, "s", -1},
    {"h", T_REAL, C_OUTPUT, V_CONTINUOUS, 1, 1.0, 1, 0, "m", -1},
    {"v", T_REAL, C_OUTPUT, V_CONTINUOUS, 1, 0.0, 1, 0, "m/s", -1},
    {"der(h)", T_REAL, C_LOCAL, V_CONTINUOUS, 0, 0, 1, 0, "m/s", H},
    {"der(v)", T_REAL, C_LOCAL, V_CONTINUOUS, 0, 0, 1, 0, "m/s2", V},
    {"g", T_REAL, C_PARAMETER, V_FIXED, 1, 9.81, 0.1, 100.0, "m/s2", -1},
    {"e", T_REAL, C_PARAMETER, V_TUNABLE, 1, 0.7, 0.0, 1.0, "", -1},
    {"bounces", T_INT, C_OUTPUT, V_DISCRETE, 0, 0, 1, 0, "", -1},
    {"t_bounce", T_REAL, C_OUTPUT, V_DISCRETE, 0, 0, 1, 0, "s", -1},
    {"resting", T_BOOL, C_OUTPUT, V_DISCRETE, 0, 0, 1, 0, "", -1},
};
const int N_VARS = sizeof VARS / sizeof VARS[0];
const int STATES[] = {H, V};
const int N_STATES = 2;
const int N_INDICATORS = 1;
const int INDICATOR_VARS[] = {H};
const int HAS_ME = 1, HAS_CS = 1;
const double DEFAULT_STEP = 0.01;

void model_outputs(Model* m) {
  m->v[DER_H] = m->v[V];
  m->v[DER_V] = m->v[RESTING] != 0.0 ? 0.0 : -m->v[G];
}
int model_derivatives(Model* m, double* dx) {
  model_outputs(m);
  dx[0] = m->v[DER_H];
  dx[1] = m->v[DER_V];
  return 0;
}
void model_indicators(Model* m, double* z) { z[0] = m->v[RESTING] != 0.0 ? 1.0 : m->v[H]; }
int model_event(Model* m, double* next) {
  (void)next;
  if (m->v[RESTING] == 0.0 && m->v[H] <= 0.0 && m->v[V] < 0.0) {
    /* Mirrored, so the indicator is positive again and rising from the bounce
     * is not another change of domain. */
    m->v[H] = fmax(-m->v[H], 1e-300);
    m->v[V] = -m->v[E] * m->v[V];
    m->v[BOUNCES] += 1;
    m->v[T_BOUNCE] = m->time;
    if (m->v[V] < 1e-3) {
      m->v[RESTING] = 1.0;
      m->v[V] = 0.0;
    }
    m->states_changed = 1;
  }
  return 0;
}
int model_do_step(Model* m, double h) { (void)m, (void)h; return 0; }
