/* A staircase driven by time events: count = floor(t / period), raised at
 * each multiple of the period announced as the next event time, and
 * x' = count, so x(t) = period n (n - 1) / 2 + n (t - n period), n = count. */
#include <math.h>

#include "test_model.h"

const char* const MODEL_NAME = "time_events";
const char* const MODEL_TOKEN = "{cadmus-test-time-events-1}";
enum { TIME, X, DER_X, COUNT, PERIOD };
const VarDef VARS[] = {
    {"time", T_REAL, C_INDEPENDENT, V_CONTINUOUS, 0, 0, 1, 0, "s", -1},
    {"x", T_REAL, C_OUTPUT, V_CONTINUOUS, 1, 0.0, 1, 0, "", -1},
    {"der(x)", T_REAL, C_LOCAL, V_CONTINUOUS, 0, 0, 1, 0, "", X},
    {"count", T_INT, C_OUTPUT, V_DISCRETE, 0, 0, 1, 0, "", -1},
    {"period", T_REAL, C_PARAMETER, V_FIXED, 1, 0.25, 0.001, 1000.0, "s", -1},
};
const int N_VARS = sizeof VARS / sizeof VARS[0];
const int STATES[] = {X};
const int N_STATES = 1;
const int N_INDICATORS = 0;
const int INDICATOR_VARS[] = {0};
const int HAS_ME = 1, HAS_CS = 1;
const double DEFAULT_STEP = 0.1;

void model_outputs(Model* m) { m->v[DER_X] = m->v[COUNT]; }
int model_derivatives(Model* m, double* dx) {
  model_outputs(m);
  dx[0] = m->v[DER_X];
  return 0;
}
void model_indicators(Model* m, double* z) { (void)m, (void)z; }
int model_event(Model* m, double* next) {
  const double p = m->v[PERIOD];
  m->v[COUNT] = floor(m->time / p + 1e-9);
  *next = (m->v[COUNT] + 1.0) * p;
  return 1;
}
int model_do_step(Model* m, double h) { (void)m, (void)h; return 0; }
