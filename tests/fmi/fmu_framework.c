/* The FMI 2.0 or 3.0 functions of a test FMU (FMI_VERSION 2 or 3), over the
 * model of models/<name>.c (test_model.h). Written against the standard's C
 * API as declared in src/fmi/fmi2_api.h and fmi3_api.h; deliberately simple:
 * a test FMU must be easy to check by reading.
 *
 * Defects for the malformed-FMU corpus, by macro: FAIL_INSTANTIATE (instantiate
 * logs an error and returns NULL), LEAVE_OUT_DERIVATIVES (no get-derivatives
 * function is exported). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "models/test_model.h"

#if FMI_VERSION == 2
#include "fmi/fmi2_api.h"
#define EXPORT __attribute__((visibility("default")))
typedef fmi2Status Status;
#define OK fmi2OK
#define ERR fmi2Error
#else
#include "fmi/fmi3_api.h"
#define EXPORT __attribute__((visibility("default")))
typedef fmi3Status Status;
#define OK fmi3OK
#define ERR fmi3Error
#endif

typedef struct {
  Model m;
  char name[128];
  int logging;
  int next_defined;
  double next_event;
#if FMI_VERSION == 2
  fmi2CallbackFunctions cb;
#else
  fmi3InstanceEnvironment env;
  fmi3LogMessageCallback log;
#endif
} Instance;

static void say(Instance* in, int error, const char* category, const char* text) {
  if (!error && !in->logging) return;
#if FMI_VERSION == 2
  if (in->cb.logger) in->cb.logger(in->cb.componentEnvironment, in->name, error ? fmi2Error : fmi2OK, category, "%s", text);
#else
  if (in->log) in->log(in->env, error ? fmi3Error : fmi3OK, category, text);
#endif
}

void model_log(Model* m, int error, const char* message) {
  say((Instance*)m->host, error, error ? "logStatusError" : "logEvents", message);
}

static void start_values(Instance* in) {
  memset(&in->m, 0, sizeof in->m);
  in->m.host = in;
  for (int i = 0; i < N_VARS; ++i) in->m.v[i] = VARS[i].has_start ? VARS[i].start : 0.0;
  in->next_defined = 0;
}

static Instance* make(const char* name, const char* token, int logging) {
  Instance* in = calloc(1, sizeof *in);
  if (!in) return NULL;
  snprintf(in->name, sizeof in->name, "%s", name ? name : "?");
  in->logging = logging;
  start_values(in);
  (void)token;
  return in;
}

static int refuse_token(Instance* in, const char* token) {
  if (token && strcmp(token, MODEL_TOKEN) == 0) return 0;
  say(in, 1, "logStatusError", "the instantiation token is not this model's");
  return 1;
}

static Status check_refs(Instance* in, const unsigned* vr, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if ((int)vr[i] >= MAX_VARS) { /* the corpus's extra variables live past N_VARS */
      say(in, 1, "logStatusError", "an undeclared value reference");
      return ERR;
    }
  }
  return OK;
}

static Status get_values(Instance* in, const unsigned* vr, size_t n, double* out) {
  if (check_refs(in, vr, n) != OK) return ERR;
  model_outputs(&in->m);
  for (size_t i = 0; i < n; ++i) out[i] = in->m.v[vr[i]];
  return OK;
}

static Status set_values(Instance* in, const unsigned* vr, size_t n, const double* values) {
  if (check_refs(in, vr, n) != OK) return ERR;
  for (size_t i = 0; i < n; ++i) in->m.v[vr[i]] = values[i];
  return OK;
}

static void event_update(Instance* in) {
  in->m.states_changed = 0;
  in->next_defined = model_event(&in->m, &in->next_event);
  model_outputs(&in->m);
}

static int derivatives(Instance* in, double* dx) { return model_derivatives(&in->m, dx); }

/* Co-Simulation without a model_do_step: RK4 in 100 substeps, the events
 * found at substep ends (good enough for a test's CS FMU, and its own). */
static Status generic_do_step(Instance* in, double t, double h) {
  Model* m = &in->m;
  if (model_do_step(m, h)) return OK;
  const int n = 100;
  const double dt = h / n;
  double x0[8], k[4][8], z0[8], z1[8];
  for (int s = 0; s < n; ++s) {
    const double ts = t + s * dt;
    model_indicators(m, z0);
    for (int i = 0; i < N_STATES; ++i) x0[i] = m->v[STATES[i]];
    for (int stage = 0; stage < 4; ++stage) {
      const double c = stage == 0 ? 0.0 : stage == 3 ? 1.0 : 0.5;
      m->time = ts + c * dt;
      for (int i = 0; i < N_STATES; ++i) m->v[STATES[i]] = x0[i] + (stage ? c * dt * k[stage - 1][i] : 0.0);
      if (derivatives(in, k[stage]) != 0) return ERR;
    }
    for (int i = 0; i < N_STATES; ++i) {
      m->v[STATES[i]] = x0[i] + dt / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
    }
    m->time = ts + dt;
    model_indicators(m, z1);
    int event = in->next_defined && m->time >= in->next_event - 1e-12;
    for (int i = 0; i < N_INDICATORS; ++i) event |= (z0[i] > 0) != (z1[i] > 0);
    if (event) event_update(in);
  }
  m->time = t + h;
  return OK;
}

#if FMI_VERSION == 2

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location,
                                     const fmi2CallbackFunctions* cb, fmi2Boolean visible, fmi2Boolean logging) {
  (void)type, (void)location, (void)visible;
  Instance* in = make(name, guid, logging);
  if (!in) return NULL;
  in->cb = *cb;
#ifdef FAIL_INSTANTIATE
  say(in, 1, "logStatusError", "this model refuses to be instantiated (a test of the error path)");
  free(in);
  return NULL;
#endif
  if (refuse_token(in, guid)) {
    free(in);
    return NULL;
  }
  say(in, 0, "logEvents", "instantiated");
  return in;
}
EXPORT void fmi2FreeInstance(fmi2Component c) { free(c); }
EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean td, fmi2Real tol, fmi2Real start, fmi2Boolean sd,
                                      fmi2Real stop) {
  (void)td, (void)tol, (void)sd, (void)stop;
  ((Instance*)c)->m.time = start;
  return fmi2OK;
}
EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  event_update(c);  /* Co-Simulation's first event; Model Exchange repeats it harmlessly */
  return fmi2OK;
}
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) {
  start_values(c);
  return fmi2OK;
}
EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
  return get_values(c, vr, n, v);
}
EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
  double d[MAX_VARS];
  if (n > MAX_VARS || get_values(c, vr, n, d) != fmi2OK) return fmi2Error;
  for (size_t i = 0; i < n; ++i) v[i] = (fmi2Integer)d[i];
  return fmi2OK;
}
EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
  return fmi2GetInteger(c, vr, n, v);
}
EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
  return set_values(c, vr, n, v);
}
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
  double d[MAX_VARS];
  if (n > MAX_VARS) return fmi2Error;
  for (size_t i = 0; i < n; ++i) d[i] = v[i];
  return set_values(c, vr, n, d);
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
  double d[MAX_VARS];
  if (n > MAX_VARS) return fmi2Error;
  for (size_t i = 0; i < n; ++i) d[i] = v[i] ? 1.0 : 0.0;
  return set_values(c, vr, n, d);
}
EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* info) {
  Instance* in = c;
  event_update(in);
  info->newDiscreteStatesNeeded = fmi2False;
  info->terminateSimulation = fmi2False;
  info->nominalsOfContinuousStatesChanged = fmi2False;
  info->valuesOfContinuousStatesChanged = in->m.states_changed;
  info->nextEventTimeDefined = in->next_defined;
  info->nextEventTime = in->next_event;
  return fmi2OK;
}
EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean no_set, fmi2Boolean* event,
                                              fmi2Boolean* stop) {
  (void)c, (void)no_set;
  *event = fmi2False;
  *stop = fmi2False;
  return fmi2OK;
}
EXPORT fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) {
  ((Instance*)c)->m.time = t;
  return fmi2OK;
}
EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n) {
  for (size_t i = 0; i < n; ++i) ((Instance*)c)->m.v[STATES[i]] = x[i];
  return fmi2OK;
}
#ifndef LEAVE_OUT_DERIVATIVES
EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t n) {
  (void)n;
  return derivatives(c, dx) == 0 ? fmi2OK : fmi2Error;
}
#endif
EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t n) {
  (void)n;
  model_indicators(&((Instance*)c)->m, z);
  return fmi2OK;
}
EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
  for (size_t i = 0; i < n; ++i) x[i] = ((Instance*)c)->m.v[STATES[i]];
  return fmi2OK;
}
EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_set) {
  (void)no_set;
  return generic_do_step(c, t, h);
}

#else /* FMI 3.0 */

static Instance* make3(fmi3String name, fmi3String token, fmi3Boolean logging, fmi3InstanceEnvironment env,
                       fmi3LogMessageCallback log) {
  Instance* in = make(name, token, logging);
  if (!in) return NULL;
  in->env = env;
  in->log = log;
#ifdef FAIL_INSTANTIATE
  say(in, 1, "logStatusError", "this model refuses to be instantiated (a test of the error path)");
  free(in);
  return NULL;
#endif
  if (refuse_token(in, token)) {
    free(in);
    return NULL;
  }
  say(in, 0, "logEvents", "instantiated");
  return in;
}

EXPORT fmi3Instance fmi3InstantiateModelExchange(fmi3String name, fmi3String token, fmi3String resources,
                                                 fmi3Boolean visible, fmi3Boolean logging,
                                                 fmi3InstanceEnvironment env, fmi3LogMessageCallback log) {
  (void)resources, (void)visible;
  if (!HAS_ME) return NULL;
  return make3(name, token, logging, env, log);
}
EXPORT fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String resources,
                                                fmi3Boolean visible, fmi3Boolean logging, fmi3Boolean event_mode,
                                                fmi3Boolean early_return, const fmi3ValueReference required[],
                                                size_t n_required, fmi3InstanceEnvironment env,
                                                fmi3LogMessageCallback log, fmi3IntermediateUpdateCallback update) {
  (void)resources, (void)visible, (void)event_mode, (void)early_return, (void)required, (void)n_required,
      (void)update;
  return make3(name, token, logging, env, log);
}
EXPORT void fmi3FreeInstance(fmi3Instance c) { free(c); }
EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean td, fmi3Float64 tol, fmi3Float64 start,
                                              fmi3Boolean sd, fmi3Float64 stop) {
  (void)td, (void)tol, (void)sd, (void)stop;
  ((Instance*)c)->m.time = start;
  return fmi3OK;
}
EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance c) {
  event_update(c);
  return fmi3OK;
}
EXPORT fmi3Status fmi3EnterEventMode(fmi3Instance c) { (void)c; return fmi3OK; }
EXPORT fmi3Status fmi3Terminate(fmi3Instance c) { (void)c; return fmi3OK; }
EXPORT fmi3Status fmi3Reset(fmi3Instance c) {
  start_values(c);
  return fmi3OK;
}
EXPORT fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n, fmi3Float64 v[], size_t nv) {
  (void)nv;
  return get_values(c, vr, n, v);
}
EXPORT fmi3Status fmi3GetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t n, fmi3Int32 v[], size_t nv) {
  (void)nv;
  double d[MAX_VARS];
  if (n > MAX_VARS || get_values(c, vr, n, d) != fmi3OK) return fmi3Error;
  for (size_t i = 0; i < n; ++i) v[i] = (fmi3Int32)d[i];
  return fmi3OK;
}
EXPORT fmi3Status fmi3GetInt64(fmi3Instance c, const fmi3ValueReference vr[], size_t n, fmi3Int64 v[], size_t nv) {
  (void)nv;
  double d[MAX_VARS];
  if (n > MAX_VARS || get_values(c, vr, n, d) != fmi3OK) return fmi3Error;
  for (size_t i = 0; i < n; ++i) v[i] = (fmi3Int64)d[i];
  return fmi3OK;
}
EXPORT fmi3Status fmi3SetInt64(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const fmi3Int64 v[], size_t nv) {
  (void)nv;
  double d[MAX_VARS];
  if (n > MAX_VARS) return fmi3Error;
  for (size_t i = 0; i < n; ++i) d[i] = (double)v[i];
  return set_values(c, vr, n, d);
}
/* Float32 and the small integer types, over the same double store. */
#define NARROW_ACCESSORS(NAME, T)                                                                       \
  EXPORT fmi3Status fmi3Get##NAME(fmi3Instance c, const fmi3ValueReference vr[], size_t n, T v[], size_t nv) { \
    (void)nv;                                                                                             \
    double d[MAX_VARS];                                                                                   \
    if (n > MAX_VARS || get_values(c, vr, n, d) != fmi3OK) return fmi3Error;                              \
    for (size_t i = 0; i < n; ++i) v[i] = (T)d[i];                                                        \
    return fmi3OK;                                                                                        \
  }                                                                                                       \
  EXPORT fmi3Status fmi3Set##NAME(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const T v[],   \
                                  size_t nv) {                                                            \
    (void)nv;                                                                                             \
    double d[MAX_VARS];                                                                                   \
    if (n > MAX_VARS) return fmi3Error;                                                                   \
    for (size_t i = 0; i < n; ++i) d[i] = (double)v[i];                                                   \
    return set_values(c, vr, n, d);                                                                       \
  }
NARROW_ACCESSORS(Float32, float)
NARROW_ACCESSORS(Int8, int8_t)
NARROW_ACCESSORS(UInt8, uint8_t)
NARROW_ACCESSORS(Int16, int16_t)
NARROW_ACCESSORS(UInt16, uint16_t)
NARROW_ACCESSORS(UInt32, uint32_t)
NARROW_ACCESSORS(UInt64, uint64_t)
EXPORT fmi3Status fmi3GetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t n, fmi3Boolean v[], size_t nv) {
  (void)nv;
  double d[MAX_VARS];
  if (n > MAX_VARS || get_values(c, vr, n, d) != fmi3OK) return fmi3Error;
  for (size_t i = 0; i < n; ++i) v[i] = d[i] != 0.0;
  return fmi3OK;
}
EXPORT fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const fmi3Float64 v[],
                                 size_t nv) {
  (void)nv;
  return set_values(c, vr, n, v);
}
EXPORT fmi3Status fmi3SetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const fmi3Int32 v[], size_t nv) {
  (void)nv;
  double d[MAX_VARS];
  if (n > MAX_VARS) return fmi3Error;
  for (size_t i = 0; i < n; ++i) d[i] = v[i];
  return set_values(c, vr, n, d);
}
EXPORT fmi3Status fmi3SetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const fmi3Boolean v[],
                                 size_t nv) {
  (void)nv;
  double d[MAX_VARS];
  if (n > MAX_VARS) return fmi3Error;
  for (size_t i = 0; i < n; ++i) d[i] = v[i] ? 1.0 : 0.0;
  return set_values(c, vr, n, d);
}
EXPORT fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean* more, fmi3Boolean* stop,
                                           fmi3Boolean* nominals, fmi3Boolean* values, fmi3Boolean* defined,
                                           fmi3Float64* next) {
  Instance* in = c;
  event_update(in);
  *more = false;
  *stop = false;
  *nominals = false;
  *values = in->m.states_changed;
  *defined = in->next_defined;
  *next = in->next_event;
  return fmi3OK;
}
EXPORT fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c) { (void)c; return fmi3OK; }
EXPORT fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean no_set, fmi3Boolean* event,
                                              fmi3Boolean* stop) {
  (void)c, (void)no_set;
  *event = false;
  *stop = false;
  return fmi3OK;
}
EXPORT fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64 t) {
  ((Instance*)c)->m.time = t;
  return fmi3OK;
}
EXPORT fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64 x[], size_t n) {
  for (size_t i = 0; i < n; ++i) ((Instance*)c)->m.v[STATES[i]] = x[i];
  return fmi3OK;
}
#ifndef LEAVE_OUT_DERIVATIVES
EXPORT fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64 dx[], size_t n) {
  (void)n;
  return derivatives(c, dx) == 0 ? fmi3OK : fmi3Error;
}
#endif
EXPORT fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64 z[], size_t n) {
  (void)n;
  model_indicators(&((Instance*)c)->m, z);
  return fmi3OK;
}
EXPORT fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64 x[], size_t n) {
  for (size_t i = 0; i < n; ++i) x[i] = ((Instance*)c)->m.v[STATES[i]];
  return fmi3OK;
}
EXPORT fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 t, fmi3Float64 h, fmi3Boolean no_set, fmi3Boolean* event,
                             fmi3Boolean* stop, fmi3Boolean* early, fmi3Float64* last) {
  (void)no_set;
  *event = false;
  *stop = false;
  *early = false;
  const fmi3Status s = generic_do_step(c, t, h);
  *last = ((Instance*)c)->m.time;
  return s;
}

#endif
