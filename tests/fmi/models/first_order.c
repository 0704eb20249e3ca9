/* Co-Simulation only: a first-order lag y' = (u - y) / tau stepped exactly,
 * y(t + h) = u + (y(t) - u) exp(-h / tau); steps counts the doStep calls. */
#include <math.h>

#include "test_model.h"

const char* const MODEL_NAME = "first_order";
const char* const MODEL_TOKEN = "{cadmus-test-first-order-1}";
enum { TIME, Y, U, TAU, STEPS };
const VarDef VARS[] = {
    {"time", T_REAL, C_INDEPENDENT, V_CONTINUOUS, 0, 0, 1, 0, "s", -1},
    {"y", T_REAL, C_OUTPUT, V_CONTINUOUS, 0, 0.0, 1, 0, "V", -1},
    {"u", T_REAL, C_INPUT, V_CONTINUOUS, 1, 0.0, -100.0, 100.0, "V", -1},
    {"tau", T_REAL, C_PARAMETER, V_TUNABLE, 1, 0.5, 0.001, 100.0, "s", -1},
    {"steps", T_INT, C_OUTPUT, V_DISCRETE, 0, 0, 1, 0, "", -1},
};
const int N_VARS = sizeof VARS / sizeof VARS[0];
const int STATES[] = {0};
const int N_STATES = 0;
const int N_INDICATORS = 0;
const int INDICATOR_VARS[] = {0};
const int HAS_ME = 0, HAS_CS = 1;
const double DEFAULT_STEP = 0.05;

void model_outputs(Model* m) { (void)m; }
int model_derivatives(Model* m, double* dx) { (void)m, (void)dx; return 0; }
void model_indicators(Model* m, double* z) { (void)m, (void)z; }
int model_event(Model* m, double* next) { (void)m, (void)next; return 0; }
int model_do_step(Model* m, double h) {
  m->v[Y] = m->v[U] + (m->v[Y] - m->v[U]) * exp(-h / m->v[TAU]);
  m->v[STEPS] += 1;
  m->time += h;
  return 1;
}
