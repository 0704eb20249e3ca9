/* A harmonic oscillator with a constant input: x' = v, v' = -k x + u, whose
 * solution is x = u/k + (x0 - u/k) cos(w t) + v0/w sin(w t), w = sqrt(k).
 * fail_at: from this time on the derivatives fail (the error path). */
#include <math.h>

#include "test_model.h"

const char* const MODEL_NAME = "linear";
const char* const MODEL_TOKEN = "{cadmus-test-linear-1}";
enum { TIME, X, V, DER_X, DER_V, K, U, FAIL_AT };
const VarDef VARS[] = {
    {"time", T_REAL, C_INDEPENDENT, V_CONTINUOUS, 0, 0, 1, 0, "s", -1},
    {"x", T_REAL, C_OUTPUT, V_CONTINUOUS, 1, 1.0, 1, 0, "m", -1},
    {"v", T_REAL, C_LOCAL, V_CONTINUOUS, 1, 0.0, 1, 0, "m/s", -1},
    {"der(x)", T_REAL, C_LOCAL, V_CONTINUOUS, 0, 0, 1, 0, "m/s", X},
    {"der(v)", T_REAL, C_LOCAL, V_CONTINUOUS, 0, 0, 1, 0, "m/s2", V},
    {"k", T_REAL, C_PARAMETER, V_FIXED, 1, 4.0, 0.01, 100.0, "1/s2", -1},
    {"u", T_REAL, C_INPUT, V_CONTINUOUS, 1, 0.0, -10.0, 10.0, "m/s2", -1},
    {"fail_at", T_REAL, C_PARAMETER, V_TUNABLE, 1, 1e300, 1, 0, "s", -1},
};
const int N_VARS = sizeof VARS / sizeof VARS[0];
const int STATES[] = {X, V};
const int N_STATES = 2;
const int N_INDICATORS = 0;
const int INDICATOR_VARS[] = {0};
const int HAS_ME = 1, HAS_CS = 1;
const double DEFAULT_STEP = 0.01;

void model_outputs(Model* m) {
  m->v[DER_X] = m->v[V];
  m->v[DER_V] = -m->v[K] * m->v[X] + m->v[U];
}
int model_derivatives(Model* m, double* dx) {
  if (m->time >= m->v[FAIL_AT]) {
    model_log(m, 1, "the derivatives fail from fail_at on (a test of the error path)");
    return -1;
  }
  model_outputs(m);
  dx[0] = m->v[DER_X];
  dx[1] = m->v[DER_V];
  return 0;
}
void model_indicators(Model* m, double* z) { (void)m, (void)z; }
int model_event(Model* m, double* next) { (void)m, (void)next; return 0; }
int model_do_step(Model* m, double h) { (void)m, (void)h; return 0; }
