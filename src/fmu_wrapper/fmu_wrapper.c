/* The binary of an FMU exported by `cadmus export-fmu` (docs/fmi.md "Export"):
 * FMI 2.0 or 3.0 (FMI_VERSION) over a compiled Cadmus plant, which it loads
 * from the FMU's resources folder (resources/plant.so) through the plant's C
 * interface (plant_abi.h). Plain C and no Cadmus library: any FMI host loads it.
 *
 * Value reference 0 is time; reference r >= 1 is element r - 1 of the plant's
 * variables counted element by element, in the plant's order (the order the
 * model description lists them in); after them, one reference per state for
 * its derivative (Model Exchange).
 *
 * Co-Simulation: doStep runs the plant's own solver for h / period steps (h a
 * whole number of periods). Model Exchange: the plant's states are the
 * continuous states, their derivatives its own equations (plant_abi.h
 * version 4, `derivatives`); the host integrates them. A plant with pre_solve
 * or post_solve has a time event at the end of each period, where they run
 * (end_period, then begin_period), as they run between the plant's own steps.
 * The exporter offers Model Exchange only for a plant whose derivatives and
 * outputs do not depend on its own step (src/fmi/continuous_form.cpp). */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cadmus/plant/plant_abi.h"

#if FMI_VERSION == 2
#include "fmi/fmi2_api.h"
typedef fmi2Status Status;
#define S_OK fmi2OK
#define S_ERROR fmi2Error
#else
#include "fmi/fmi3_api.h"
typedef fmi3Status Status;
#define S_OK fmi3OK
#define S_ERROR fmi3Error
#endif

#define EXPORT __attribute__((visibility("default")))

typedef struct {
  char name[128];
  void* lib;
  const cadmus_plant_abi* abi;
  void* plant;
  uint32_t n_refs;
  uint32_t* variable; /* per reference - 1 */
  uint32_t* element;
  double time;
  int dirty;          /* inputs or parameters set since the outputs were computed */
  int states_written; /* states set from outside since the last step */
  /* Model Exchange */
  int me;
  uint32_t n_states;
  double* x;          /* the plant's states: contiguous, variables 0 .. n_states - 1 */
  double* dx;         /* their derivatives at (time, x) once `evaluated` */
  double* x_before;   /* the states before an event, to tell whether it changed them */
  int evaluated;      /* dx and the outputs are those of the present time, states, inputs */
  int begun;          /* the first period has begun (pre_solve at t = 0, the first event) */
#if FMI_VERSION == 2
  fmi2CallbackFunctions cb;
#else
  fmi3InstanceEnvironment env;
  fmi3LogMessageCallback log;
#endif
} Wrapper;

static void say(Wrapper* w, const char* text) {
#if FMI_VERSION == 2
  if (w->cb.logger) w->cb.logger(w->cb.componentEnvironment, w->name, fmi2Error, "logStatusError", "%s", text);
#else
  if (w->log) w->log(w->env, fmi3Error, "logStatusError", text);
#endif
}

static Status fail(Wrapper* w, const char* what) {
  char text[1024];
  const char* why = w->abi ? w->abi->last_error() : "";
  snprintf(text, sizeof text, "%s%s%s", what, why && *why ? ": " : "", why ? why : "");
  say(w, text);
  return S_ERROR;
}

/* A file:// URI or a path, as a path. */
static void resource_path(const char* location, char* out, size_t size) {
  const char* p = location ? location : "";
  if (strncmp(p, "file://", 7) == 0) p += 7;
  else if (strncmp(p, "file:", 5) == 0) p += 5;
  size_t n = 0;
  for (; *p && n + 1 < size; ++p) {
    if (p[0] == '%' && p[1] && p[2]) {
      char hex[3] = {p[1], p[2], 0};
      out[n++] = (char)strtol(hex, NULL, 16);
      p += 2;
    } else {
      out[n++] = *p;
    }
  }
  out[n] = 0;
  if (n > 0 && out[n - 1] == '/') out[n - 1] = 0;
}

static size_t type_size(int32_t type) {
  static const size_t sizes[] = {4, 8, 1, 2, 4, 8, 1, 2, 4, 8};
  return sizes[type];
}

static int open_plant(Wrapper* w, const char* resources) {
  char path[4096];
  /* The plant carries the model library inside it, its symbols hidden: it
   * needs nothing else of Cadmus, and binds to nothing of the host's. */
  snprintf(path, sizeof path, "%s/plant.so", resources);
  w->lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!w->lib) {
    say(w, dlerror());
    return 0;
  }
  cadmus_plant_entry_fn entry = (cadmus_plant_entry_fn)dlsym(w->lib, CADMUS_PLANT_ENTRY);
  w->abi = entry ? entry() : NULL;
  if (!w->abi || w->abi->abi_version != CADMUS_PLANT_ABI_VERSION) {
    say(w, "resources/plant.so is not a Cadmus plant of this FMU's plant interface version");
    w->abi = NULL;
    return 0;
  }
  if (w->abi->create(&w->plant) != CADMUS_PLANT_OK) {
    fail(w, "the plant could not be created");
    return 0;
  }
  uint32_t n = 0;
  for (uint32_t i = 0; i < w->abi->variable_count; ++i) n += w->abi->variables[i].length;
  w->n_refs = n;
  w->n_states = w->abi->state_count;
  w->x = w->n_states ? (double*)w->abi->address(w->plant, 0) : NULL;
  w->dx = calloc(w->n_states ? w->n_states : 1, sizeof *w->dx);
  w->x_before = calloc(w->n_states ? w->n_states : 1, sizeof *w->x_before);
  w->variable = calloc(n ? n : 1, sizeof *w->variable);
  w->element = calloc(n ? n : 1, sizeof *w->element);
  n = 0;
  for (uint32_t i = 0; i < w->abi->variable_count; ++i) {
    for (uint32_t e = 0; e < w->abi->variables[i].length; ++e, ++n) {
      w->variable[n] = i;
      w->element[n] = e;
    }
  }
  return 1;
}

static void close_wrapper(Wrapper* w) {
  if (!w) return;
  if (w->abi && w->plant) w->abi->destroy(w->plant);
  if (w->lib) dlclose(w->lib);
  free(w->variable);
  free(w->element);
  free(w->dx);
  free(w->x_before);
  free(w);
}

static int token_fits(const Wrapper* w, const char* token) {
  char expected[256];
  snprintf(expected, sizeof expected, "{cadmus-plant-%s-", w->abi->name);
  return token && strncmp(token, expected, strlen(expected)) == 0;
}

static Wrapper* make(const char* name, int me) {
  Wrapper* w = calloc(1, sizeof *w);
  if (w) snprintf(w->name, sizeof w->name, "%s", name ? name : "?");
  if (w) w->me = me;
  return w;
}

static Wrapper* finish_make(Wrapper* w, const char* token, const char* location) {
  char resources[4096];
  resource_path(location, resources, sizeof resources);
  if (!open_plant(w, resources)) {
    close_wrapper(w);
    return NULL;
  }
  if (!token_fits(w, token)) {
    say(w, "the instantiation token is not this plant's");
    close_wrapper(w);
    return NULL;
  }
  return w;
}

static void* storage(Wrapper* w, uint32_t ref) {
  const uint32_t v = w->variable[ref - 1];
  return (char*)w->abi->address(w->plant, v) + w->element[ref - 1] * type_size(w->abi->variables[v].type);
}

static double read_value(Wrapper* w, uint32_t ref) {
  if (ref == 0) return w->time;
  if (ref > w->n_refs) return w->dx[ref - w->n_refs - 1];
  const void* p = storage(w, ref);
  switch (w->abi->variables[w->variable[ref - 1]].type) {
    case CADMUS_F32: return *(const float*)p;
    case CADMUS_F64: return *(const double*)p;
    case CADMUS_I8: return *(const int8_t*)p;
    case CADMUS_I16: return *(const int16_t*)p;
    case CADMUS_I32: return *(const int32_t*)p;
    case CADMUS_I64: return (double)*(const int64_t*)p;
    case CADMUS_U8: return *(const uint8_t*)p;
    case CADMUS_U16: return *(const uint16_t*)p;
    case CADMUS_U32: return *(const uint32_t*)p;
    default: return (double)*(const uint64_t*)p;
  }
}

static void write_value(Wrapper* w, uint32_t ref, double v) {
  void* p = storage(w, ref);
  switch (w->abi->variables[w->variable[ref - 1]].type) {
    case CADMUS_F32: *(float*)p = (float)v; break;
    case CADMUS_F64: *(double*)p = v; break;
    case CADMUS_I8: *(int8_t*)p = (int8_t)v; break;
    case CADMUS_I16: *(int16_t*)p = (int16_t)v; break;
    case CADMUS_I32: *(int32_t*)p = (int32_t)v; break;
    case CADMUS_I64: *(int64_t*)p = (int64_t)v; break;
    case CADMUS_U8: *(uint8_t*)p = (uint8_t)v; break;
    case CADMUS_U16: *(uint16_t*)p = (uint16_t)v; break;
    case CADMUS_U32: *(uint32_t*)p = (uint32_t)v; break;
    default: *(uint64_t*)p = (uint64_t)v; break;
  }
}

static Status refs_ok(Wrapper* w, const uint32_t* vr, size_t n) {
  const uint32_t last = w->n_refs + w->n_states;
  for (size_t i = 0; i < n; ++i) {
    if (vr[i] > last) {
      say(w, "a value reference this FMU does not declare");
      return S_ERROR;
    }
  }
  return S_OK;
}

/* Model Exchange: the derivatives and outputs at the present time, states and
 * inputs, computed once however many of them are read. */
static Status evaluate(Wrapper* w) {
  if (w->evaluated) return S_OK;
  if (w->abi->derivatives(w->plant, w->time, w->dx) != CADMUS_PLANT_OK) return fail(w, "the derivatives failed");
  w->evaluated = 1;
  w->dirty = w->states_written = 0;
  return S_OK;
}

/* Before values are read: what was set since is taken in. */
static Status settle(Wrapper* w) {
  if (w->me) return evaluate(w);
  if (w->states_written) {
    w->states_written = 0;
    w->dirty = 0;
    if (w->abi->states_edited(w->plant) != CADMUS_PLANT_OK) return fail(w, "the plant refused the states set");
  }
  if (w->dirty) {
    w->dirty = 0;
    if (w->abi->refresh_outputs(w->plant) != CADMUS_PLANT_OK) return fail(w, "computing the outputs failed");
  }
  return S_OK;
}

static Status get_doubles(Wrapper* w, const uint32_t* vr, size_t n, double* out) {
  if (refs_ok(w, vr, n) != S_OK || settle(w) != S_OK) return S_ERROR;
  /* Co-Simulation declares the derivatives too (one model description for
   * both interfaces): they are computed when asked for. */
  for (size_t i = 0; !w->me && i < n; ++i) {
    if (vr[i] <= w->n_refs) continue;
    if (w->abi->derivatives(w->plant, w->time, w->dx) != CADMUS_PLANT_OK) return fail(w, "the derivatives failed");
    break;
  }
  for (size_t i = 0; i < n; ++i) out[i] = read_value(w, vr[i]);
  return S_OK;
}

static Status set_doubles(Wrapper* w, const uint32_t* vr, size_t n, const double* in) {
  if (refs_ok(w, vr, n) != S_OK) return S_ERROR;
  for (size_t i = 0; i < n; ++i) {
    if (vr[i] == 0) continue;
    const int32_t kind = vr[i] > w->n_refs ? CADMUS_VARIABLE : w->abi->variables[w->variable[vr[i] - 1]].kind;
    if (kind == CADMUS_CONSTANT) {
      say(w, "a constant cannot be set");
      return S_ERROR;
    }
    if (vr[i] > w->n_refs) {
      say(w, "a derivative cannot be set");
      return S_ERROR;
    }
    write_value(w, vr[i], in[i]);
    if (kind == CADMUS_STATE) w->states_written = 1;
    else w->dirty = 1;
    w->evaluated = 0;
  }
  return S_OK;
}

static Status step_plant(Wrapper* w, long steps) {
  if (settle(w) != S_OK) return S_ERROR;
  for (long k = 0; k < steps; ++k) {
    int32_t state = -1;
    const int32_t s = w->abi->step(w->plant, &state);
    if (s == CADMUS_PLANT_NON_FINITE) {
      say(w, "a state of the plant is no longer finite");
      return S_ERROR;
    }
    if (s != CADMUS_PLANT_OK) return fail(w, "the plant's step failed");
  }
  return S_OK;
}

static Status do_step(Wrapper* w, double t, double h) {
  const double period = w->abi->sample_time_s;
  const long n = lround(h / period);
  if (n < 1 || fabs(n * period - h) > 1e-9 * h) {
    char text[256];
    snprintf(text, sizeof text, "the communication step %.17g s is not a whole number of the plant's %.17g s periods",
             h, period);
    say(w, text);
    return S_ERROR;
  }
  const Status s = step_plant(w, n);
  if (s == S_OK) w->time = t + h;
  return s;
}

/* Model Exchange: a plant with pre_solve or post_solve has a time event at
 * each end of a period; one without has none. */
static int has_time_events(const Wrapper* w) { return w->abi->sampled != 0; }

static double next_event(const Wrapper* w) {
  return (double)(w->abi->step_index(w->plant) + 1) * w->abi->sample_time_s;
}

static Status check_end(Wrapper* w, int32_t s) {
  if (s == CADMUS_PLANT_NON_FINITE) {
    say(w, "a state of the plant is no longer finite");
    return S_ERROR;
  }
  return s == CADMUS_PLANT_OK ? S_OK : fail(w, "the plant's post_solve failed");
}

/* The event at the present time: the first one (after initialisation) begins
 * the first period with pre_solve at t = 0; each later one ends the periods
 * that ended by now with post_solve, then begins the next with pre_solve, as
 * between two of the plant's own steps. The values before it are the plant's
 * record at that time. *changed says whether a state was written. */
static Status event_update(Wrapper* w, int* changed) {
  *changed = 0;
  if (!has_time_events(w)) return S_OK;
  const double period = w->abi->sample_time_s;
  const size_t bytes = w->n_states * sizeof *w->x;
  if (bytes) memcpy(w->x_before, w->x, bytes);
  if (!w->begun) {
    if (w->abi->begin_period(w->plant) != CADMUS_PLANT_OK) return fail(w, "the plant's pre_solve failed");
    w->begun = 1;
  }
  while (w->time >= next_event(w) - 1e-9 * period) {
    int32_t state = -1;
    if (check_end(w, w->abi->end_period(w->plant, &state)) != S_OK) return S_ERROR;
    if (w->abi->begin_period(w->plant) != CADMUS_PLANT_OK) return fail(w, "the plant's pre_solve failed");
  }
  *changed = bytes && memcmp(w->x_before, w->x, bytes) != 0;
  w->evaluated = 0;
  return S_OK;
}

static Status exit_initialization(Wrapper* w) { return settle(w); }

static void set_time(Wrapper* w, double t) {
  if (t != w->time) w->evaluated = 0;
  w->time = t;
}

static Status get_states(Wrapper* w, double* x, size_t n) {
  if (n != w->n_states) return fail(w, "the number of continuous states is not this FMU's");
  if (n) memcpy(x, w->x, n * sizeof *x);
  return S_OK;
}

static Status set_states(Wrapper* w, const double* x, size_t n) {
  if (n != w->n_states) return fail(w, "the number of continuous states is not this FMU's");
  if (n && memcmp(x, w->x, n * sizeof *x) != 0) {
    memcpy(w->x, x, n * sizeof *x);
    w->evaluated = 0;
  }
  return S_OK;
}

static Status get_derivatives(Wrapper* w, double* dx, size_t n) {
  if (n != w->n_states) return fail(w, "the number of continuous states is not this FMU's");
  if (evaluate(w) != S_OK) return S_ERROR;
  if (n) memcpy(dx, w->dx, n * sizeof *dx);
  return S_OK;
}

static Status get_nominals(Wrapper* w, double* x, size_t n) {
  if (n != w->n_states) return fail(w, "the number of continuous states is not this FMU's");
  for (size_t i = 0; i < n; ++i) x[i] = 1.0; /* the plant declares no scales */
  return S_OK;
}

static Status reset_plant(Wrapper* w) {
  w->time = 0.0;
  w->dirty = w->states_written = w->evaluated = w->begun = 0;
  return w->abi->reset(w->plant) == CADMUS_PLANT_OK ? S_OK : fail(w, "the plant's reset failed");
}

#if FMI_VERSION == 2

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location,
                                     const fmi2CallbackFunctions* cb, fmi2Boolean visible, fmi2Boolean logging) {
  (void)visible, (void)logging;
  Wrapper* w = make(name, type == fmi2ModelExchange);
  if (!w) return NULL;
  if (cb) w->cb = *cb;
  return finish_make(w, guid, location);
}
EXPORT void fmi2FreeInstance(fmi2Component c) { close_wrapper(c); }
EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean td, fmi2Real tol, fmi2Real start, fmi2Boolean sd,
                                      fmi2Real stop) {
  (void)td, (void)tol, (void)sd, (void)stop;
  ((Wrapper*)c)->time = start;
  return fmi2OK;
}
EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) { return exit_initialization(c); }
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) { return reset_plant(c); }
EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
  return get_doubles(c, vr, n, v);
}
EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
  return set_doubles(c, vr, n, v);
}
EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
  (void)vr, (void)v;
  if (n) return fail(c, "this FMU has no Integer variables");
  return fmi2OK;
}
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
  return fmi2GetInteger(c, vr, n, (fmi2Integer*)v);
}
EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
  return fmi2GetInteger(c, vr, n, v);
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
  return fmi2GetInteger(c, vr, n, (fmi2Boolean*)v);
}
EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_set) {
  (void)no_set;
  return do_step(c, t, h);
}
EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* info) {
  Wrapper* w = c;
  int changed = 0;
  const fmi2Status s = event_update(w, &changed);
  info->newDiscreteStatesNeeded = fmi2False;
  info->terminateSimulation = fmi2False;
  info->nominalsOfContinuousStatesChanged = fmi2False;
  info->valuesOfContinuousStatesChanged = changed ? fmi2True : fmi2False;
  info->nextEventTimeDefined = has_time_events(w) ? fmi2True : fmi2False;
  info->nextEventTime = has_time_events(w) ? next_event(w) : 0.0;
  return s;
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
  set_time(c, t);
  return fmi2OK;
}
EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n) { return set_states(c, x, n); }
EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n) { return get_states(c, x, n); }
EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t n) { return get_derivatives(c, dx, n); }
EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
  return get_nominals(c, x, n);
}
EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t n) {
  (void)z;
  return n ? fail(c, "this FMU has no event indicators") : fmi2OK;
}

#else

static Wrapper* make3(fmi3String name, fmi3String token, fmi3String resources, fmi3InstanceEnvironment env,
                      fmi3LogMessageCallback log, int me) {
  Wrapper* w = make(name, me);
  if (!w) return NULL;
  w->env = env;
  w->log = log;
  return finish_make(w, token, resources);
}
EXPORT fmi3Instance fmi3InstantiateModelExchange(fmi3String name, fmi3String token, fmi3String resources,
                                                 fmi3Boolean visible, fmi3Boolean logging,
                                                 fmi3InstanceEnvironment env, fmi3LogMessageCallback log) {
  (void)visible, (void)logging;
  return make3(name, token, resources, env, log, 1);
}
EXPORT fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String resources,
                                                fmi3Boolean visible, fmi3Boolean logging, fmi3Boolean event_mode,
                                                fmi3Boolean early_return, const fmi3ValueReference required[],
                                                size_t n_required, fmi3InstanceEnvironment env,
                                                fmi3LogMessageCallback log, fmi3IntermediateUpdateCallback update) {
  (void)visible, (void)logging, (void)event_mode, (void)early_return, (void)required, (void)n_required, (void)update;
  return make3(name, token, resources, env, log, 0);
}
EXPORT void fmi3FreeInstance(fmi3Instance c) { close_wrapper(c); }
EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean td, fmi3Float64 tol, fmi3Float64 start,
                                              fmi3Boolean sd, fmi3Float64 stop) {
  (void)td, (void)tol, (void)sd, (void)stop;
  ((Wrapper*)c)->time = start;
  return fmi3OK;
}
EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance c) { return exit_initialization(c); }
EXPORT fmi3Status fmi3EnterEventMode(fmi3Instance c) { (void)c; return fmi3OK; }
EXPORT fmi3Status fmi3Terminate(fmi3Instance c) { (void)c; return fmi3OK; }
EXPORT fmi3Status fmi3Reset(fmi3Instance c) { return reset_plant(c); }
EXPORT fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n, fmi3Float64 v[], size_t nv) {
  (void)nv;
  return get_doubles(c, vr, n, v);
}
EXPORT fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const fmi3Float64 v[],
                                 size_t nv) {
  (void)nv;
  return set_doubles(c, vr, n, v);
}
EXPORT fmi3Status fmi3GetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t n, fmi3Int32 v[], size_t nv) {
  (void)vr, (void)v, (void)nv;
  return n ? fail(c, "this FMU has no Int32 variables") : fmi3OK;
}
EXPORT fmi3Status fmi3SetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const fmi3Int32 v[], size_t nv) {
  return fmi3GetInt32(c, vr, n, (fmi3Int32*)v, nv);
}
EXPORT fmi3Status fmi3GetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t n, fmi3Boolean v[], size_t nv) {
  (void)vr, (void)v, (void)nv;
  return n ? fail(c, "this FMU has no Boolean variables") : fmi3OK;
}
EXPORT fmi3Status fmi3SetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const fmi3Boolean v[],
                                 size_t nv) {
  return fmi3GetBoolean(c, vr, n, (fmi3Boolean*)v, nv);
}
EXPORT fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 t, fmi3Float64 h, fmi3Boolean no_set, fmi3Boolean* event,
                             fmi3Boolean* stop, fmi3Boolean* early, fmi3Float64* last) {
  (void)no_set;
  *event = false;
  *stop = false;
  *early = false;
  const fmi3Status s = do_step(c, t, h);
  *last = ((Wrapper*)c)->time;
  return s;
}
EXPORT fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean* more, fmi3Boolean* stop,
                                           fmi3Boolean* nominals, fmi3Boolean* values, fmi3Boolean* defined,
                                           fmi3Float64* next) {
  Wrapper* w = c;
  int changed = 0;
  const fmi3Status s = event_update(w, &changed);
  *more = false;
  *stop = false;
  *nominals = false;
  *values = changed != 0;
  *defined = has_time_events(w) != 0;
  *next = has_time_events(w) ? next_event(w) : 0.0;
  return s;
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
  set_time(c, t);
  return fmi3OK;
}
EXPORT fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64 x[], size_t n) { return set_states(c, x, n); }
EXPORT fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64 x[], size_t n) { return get_states(c, x, n); }
EXPORT fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64 dx[], size_t n) {
  return get_derivatives(c, dx, n);
}
EXPORT fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64 x[], size_t n) {
  return get_nominals(c, x, n);
}
EXPORT fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t* n) {
  *n = ((Wrapper*)c)->n_states;
  return fmi3OK;
}
EXPORT fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t* n) {
  (void)c;
  *n = 0;
  return fmi3OK;
}
EXPORT fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64 z[], size_t n) {
  (void)z;
  return n ? fail(c, "this FMU has no event indicators") : fmi3OK;
}

#endif
