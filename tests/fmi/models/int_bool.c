/* Integer and boolean variables: n_out = 2 n_in + offset,
 * active = enable and n_in > 0, x' = n_in while enabled, 0 otherwise.
 * Past the table, for describe's "int64" variant (FMI 3): the value at
 * reference N_VARS is copied to N_VARS + 1, a parameter to an output; for
 * the "narrow" variant, N_VARS + 2 + 2 i to N_VARS + 3 + 2 i (i < 7). */
#include "test_model.h"

const char* const MODEL_NAME = "int_bool";
const char* const MODEL_TOKEN = "{cadmus-test-int-bool-1}";
enum { TIME, N_IN, ENABLE, OFFSET, N_OUT, ACTIVE, X, DER_X };
const VarDef VARS[] = {
    {"time", T_REAL, C_INDEPENDENT, V_CONTINUOUS, 0, 0, 1, 0, "s", -1},
    {"n_in", T_INT, C_INPUT, V_DISCRETE, 1, 1, -100, 100, "", -1},
    {"enable", T_BOOL, C_INPUT, V_DISCRETE, 1, 1, 1, 0, "", -1},
    {"offset", T_INT, C_PARAMETER, V_FIXED, 1, 3, -1000, 1000, "", -1},
    {"n_out", T_INT, C_OUTPUT, V_DISCRETE, 0, 0, 1, 0, "", -1},
    {"active", T_BOOL, C_OUTPUT, V_DISCRETE, 0, 0, 1, 0, "", -1},
    {"x", T_REAL, C_OUTPUT, V_CONTINUOUS, 1, 0.0, 1, 0, "", -1},
    {"der(x)", T_REAL, C_LOCAL, V_CONTINUOUS, 0, 0, 1, 0, "", X},
};
const int N_VARS = sizeof VARS / sizeof VARS[0];
const int STATES[] = {X};
const int N_STATES = 1;
const int N_INDICATORS = 0;
const int INDICATOR_VARS[] = {0};
const int HAS_ME = 1, HAS_CS = 1;
const double DEFAULT_STEP = 0.1;

void model_outputs(Model* m) {
  m->v[N_OUT] = 2 * m->v[N_IN] + m->v[OFFSET];
  m->v[ACTIVE] = m->v[ENABLE] != 0.0 && m->v[N_IN] > 0;
  m->v[DER_X] = m->v[ENABLE] != 0.0 ? m->v[N_IN] : 0.0;
  m->v[N_VARS + 1] = m->v[N_VARS];
  for (int i = 0; i < 7; ++i) m->v[N_VARS + 3 + 2 * i] = m->v[N_VARS + 2 + 2 * i];
}
int model_derivatives(Model* m, double* dx) {
  model_outputs(m);
  dx[0] = m->v[DER_X];
  return 0;
}
void model_indicators(Model* m, double* z) { (void)m, (void)z; }
int model_event(Model* m, double* next) { (void)m, (void)next; return 0; }
int model_do_step(Model* m, double h) { (void)m, (void)h; return 0; }
