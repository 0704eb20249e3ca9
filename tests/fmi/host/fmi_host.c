/* A small, independent FMI host for the tests, in plain C against the
 * standard's C API (FMI 2.0 and 3.0), sharing no code with Cadmus's importer:
 * its own declarations of the few functions it calls, its own scan of the
 * model description. It runs an unpacked FMU through Co-Simulation (doStep)
 * or Model Exchange, integrating the continuous states itself with the
 * classical fourth-order Runge-Kutta method (me) or the explicit Euler method
 * (me-euler) at a fixed step, handling time events at the step's end, and
 * prints one CSV row per step:
 *
 *   fmi_host DIR 2|3 cs|me|me-euler STEP STEPS [name=value ...] -- name ...
 *
 * DIR is the unpacked FMU; values are set after instantiation, before
 * initialisation. Under Model Exchange a row holds the values at t as the
 * integration reached it, before an event at t is handled (the left limits).
 * Exit status 1 with a message on any failure. */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void* Instance;
typedef int Status2; /* fmi2Status: 0 ok, 1 warning, 2 discard, 3 error, 4 fatal */

typedef struct {
  void (*logger)(void*, const char*, int, const char*, const char*, ...);
  void* (*allocate)(size_t, size_t);
  void (*release)(void*);
  void (*step_finished)(void*, int);
  void* environment;
} Callbacks2;

typedef struct {
  int new_discrete_states_needed, terminate, nominals_changed, values_changed, next_time_defined;
  double next_time;
} EventInfo2;

static char text[1 << 20];
static void* lib;

static void die(const char* what, const char* detail) {
  fprintf(stderr, "fmi_host: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
  exit(1);
}

static void* need(const char* name) {
  void* f = dlsym(lib, name);
  if (!f) die("the FMU's binary lacks", name);
  return f;
}

static void logger2(void* env, const char* instance, int status, const char* category, const char* message, ...) {
  (void)env;
  va_list args;
  va_start(args, message);
  fprintf(stderr, "fmi_host: log %s [%s] %d: ", instance, category ? category : "", status);
  vfprintf(stderr, message, args);
  fprintf(stderr, "\n");
  va_end(args);
}
static void logger3(void* env, int status, const char* category, const char* message) {
  (void)env;
  fprintf(stderr, "fmi_host: log [%s] %d: %s\n", category ? category : "", status, message);
}

/* The value of attribute `name` in the text from p up to the element's end. */
static int attribute(const char* p, const char* name, char* out, size_t size) {
  const char* end = strchr(p, '>');
  char key[128];
  snprintf(key, sizeof key, " %s=\"", name);
  const char* a = strstr(p, key);
  if (!a || (end && a > end)) return 0;
  a += strlen(key);
  size_t n = 0;
  while (a[n] && a[n] != '"' && n + 1 < size) {
    out[n] = a[n];
    ++n;
  }
  out[n] = 0;
  return 1;
}

static unsigned reference_of(const char* name) {
  char key[256];
  snprintf(key, sizeof key, "name=\"%s\"", name);
  const char* p = strstr(text, key);
  if (!p) die("the model description has no variable", name);
  while (p > text && *p != '<') --p;
  char vr[32];
  if (!attribute(p, "valueReference", vr, sizeof vr)) die("no valueReference for", name);
  return (unsigned)strtoul(vr, NULL, 10);
}

/* The number of continuous states: the model structure's derivatives. */
static size_t count_states(int version) {
  size_t n = 0;
  if (version == 3) {
    for (const char* p = text; (p = strstr(p, "<ContinuousStateDerivative")) != NULL; ++p) ++n;
    return n;
  }
  const char* p = strstr(text, "<Derivatives>");
  const char* end = p ? strstr(p, "</Derivatives>") : NULL;
  for (; p && (p = strstr(p, "<Unknown")) != NULL && p < end; ++p) ++n;
  return n;
}

/* The Model Exchange calls the integrator makes, the same shape in both versions. */
typedef struct {
  Instance c;
  int (*set_time)(Instance, double);
  int (*set_states)(Instance, const double*, size_t);
  int (*get_states)(Instance, double*, size_t);
  int (*get_derivatives)(Instance, double*, size_t);
  size_t n;
} Model;

static void slope(const Model* m, double t, const double* x, double* dx) {
  if (m->set_time(m->c, t) > 1 || m->set_states(m->c, x, m->n) > 1 || m->get_derivatives(m->c, dx, m->n) > 1) {
    die("evaluating the derivatives failed", NULL);
  }
}

/* One step of h from t: RK4 (k1..k4 at t, t + h/2, t + h/2, t + h) or Euler;
 * the FMU is left at t + h with the new states. */
static void integrate(const Model* m, double t, double h, bool euler) {
  enum { kMax = 256 };
  double x[kMax], k1[kMax], k2[kMax], k3[kMax], k4[kMax], y[kMax];
  const size_t n = m->n;
  if (n > kMax) die("too many continuous states for this host", NULL);
  if (n == 0) {
    if (m->set_time(m->c, t + h) > 1) die("setting the time failed", NULL);
    return;
  }
  if (m->get_states(m->c, x, n) > 1) die("reading the continuous states failed", NULL);
  slope(m, t, x, k1);
  if (euler) {
    for (size_t i = 0; i < n; ++i) y[i] = x[i] + h * k1[i];
  } else {
    for (size_t i = 0; i < n; ++i) y[i] = x[i] + 0.5 * h * k1[i];
    slope(m, t + 0.5 * h, y, k2);
    for (size_t i = 0; i < n; ++i) y[i] = x[i] + 0.5 * h * k2[i];
    slope(m, t + 0.5 * h, y, k3);
    for (size_t i = 0; i < n; ++i) y[i] = x[i] + h * k3[i];
    slope(m, t + h, y, k4);
    for (size_t i = 0; i < n; ++i) y[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  if (m->set_time(m->c, t + h) > 1 || m->set_states(m->c, y, n) > 1) die("setting the new states failed", NULL);
}

static void read_description(const char* dir) {
  char path[4096];
  snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
  FILE* f = fopen(path, "rb");
  if (!f) die("cannot open", path);
  const size_t n = fread(text, 1, sizeof text - 1, f);
  text[n] = 0;
  fclose(f);
}

int main(int argc, char** argv) {
  if (argc < 7) die("usage: fmi_host DIR 2|3 cs|me STEP STEPS [name=value ...] -- name ...", NULL);
  const char* dir = argv[1];
  const int version = atoi(argv[2]);
  const bool cs = strcmp(argv[3], "cs") == 0;
  const bool euler = strcmp(argv[3], "me-euler") == 0;
  if (!cs && !euler && strcmp(argv[3], "me") != 0) die("the interface is cs, me or me-euler, not", argv[3]);
  const double h = atof(argv[4]);
  const long steps = atol(argv[5]);
  read_description(dir);
  const size_t n_states = count_states(version);
  const char* root = strstr(text, "<fmiModelDescription");
  if (!root) die("not a model description", dir);
  char id[256], token[512];
  const char* iface = strstr(text, cs ? "<CoSimulation" : "<ModelExchange");
  if (!iface || !attribute(iface, "modelIdentifier", id, sizeof id)) die("the FMU does not offer", argv[3]);
  if (!attribute(root, version == 2 ? "guid" : "instantiationToken", token, sizeof token)) die("no token", NULL);

  char path[4096];
  snprintf(path, sizeof path, "%s/binaries/%s/%s.so", dir, version == 2 ? "linux64" : "x86_64-linux", id);
  lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!lib) die("cannot load", dlerror());
  char resources[4096];

  int a = 6;
  unsigned set_vr[64];
  double set_value[64];
  int n_set = 0;
  for (; a < argc && strcmp(argv[a], "--") != 0; ++a) {
    char name[256];
    const char* eq = strchr(argv[a], '=');
    if (!eq || n_set == 64) die("not name=value", argv[a]);
    snprintf(name, sizeof name, "%.*s", (int)(eq - argv[a]), argv[a]);
    set_vr[n_set] = reference_of(name);
    set_value[n_set++] = atof(eq + 1);
  }
  unsigned out_vr[64];
  int n_out = 0;
  printf("time");
  for (++a; a < argc && n_out < 64; ++a) {
    out_vr[n_out++] = reference_of(argv[a]);
    printf(",%s", argv[a]);
  }
  printf("\n");
  double values[64];

  if (version == 2) {
    snprintf(resources, sizeof resources, "file://%s/resources", dir);
    Callbacks2 cb = {logger2, calloc, free, NULL, NULL};
    Instance (*instantiate)(const char*, int, const char*, const char*, const Callbacks2*, int, int) =
        need("fmi2Instantiate");
    Status2 (*setup)(Instance, int, double, double, int, double) = need("fmi2SetupExperiment");
    Status2 (*enter)(Instance) = need("fmi2EnterInitializationMode");
    Status2 (*exit_init)(Instance) = need("fmi2ExitInitializationMode");
    Status2 (*set_real)(Instance, const unsigned*, size_t, const double*) = need("fmi2SetReal");
    Status2 (*get_real)(Instance, const unsigned*, size_t, double*) = need("fmi2GetReal");
    Instance c = instantiate("host", cs ? 1 : 0, token, resources, &cb, 0, 0);
    if (!c) die("fmi2Instantiate failed", NULL);
    if (n_set && set_real(c, set_vr, (size_t)n_set, set_value) > 1) die("fmi2SetReal failed", NULL);
    if (setup(c, 0, 0.0, 0.0, 0, 0.0) > 1 || enter(c) > 1 || exit_init(c) > 1) die("initialisation failed", NULL);
    Status2 (*do_step)(Instance, double, double, int) = cs ? need("fmi2DoStep") : NULL;
    Status2 (*new_discrete)(Instance, EventInfo2*) = cs ? NULL : need("fmi2NewDiscreteStates");
    Status2 (*continuous)(Instance) = cs ? NULL : need("fmi2EnterContinuousTimeMode");
    Status2 (*event_mode)(Instance) = cs ? NULL : need("fmi2EnterEventMode");
    Model m = {c, cs ? NULL : need("fmi2SetTime"), cs ? NULL : need("fmi2SetContinuousStates"),
               cs ? NULL : need("fmi2GetContinuousStates"), cs ? NULL : need("fmi2GetDerivatives"), n_states};
    Status2 (*completed)(Instance, int, int*, int*) = cs ? NULL : need("fmi2CompletedIntegratorStep");
    EventInfo2 info = {1, 0, 0, 0, 0, 0.0};
    for (long k = 0; k <= steps; ++k) {
      const double t = k * h;
      if (k > 0) {
        if (cs) {
          if (do_step(c, (k - 1) * h, h, 1) > 1) die("fmi2DoStep failed", NULL);
        } else {
          integrate(&m, (k - 1) * h, h, euler);
          int enter_event = 0, terminate = 0;
          if (completed(c, 1, &enter_event, &terminate) > 1) die("fmi2CompletedIntegratorStep failed", NULL);
        }
      }
      if (n_out && get_real(c, out_vr, (size_t)n_out, values) > 1) die("fmi2GetReal failed", NULL);
      printf("%.17g", t);
      for (int i = 0; i < n_out; ++i) printf(",%.17g", values[i]);
      printf("\n");
      /* The event iteration after initialisation (the FMU is in event mode), and
       * at each time event the integration reached. */
      if (!cs && (k == 0 || (info.next_time_defined && info.next_time <= t + 1e-9 * h))) {
        if (k > 0) event_mode(c);
        info.new_discrete_states_needed = 1;
        while (info.new_discrete_states_needed) {
          if (new_discrete(c, &info) > 1) die("fmi2NewDiscreteStates failed", NULL);
        }
        continuous(c);
      }
    }
    /* As every host ends: the FMU frees what it took (checked under ASan). */
    Status2 (*terminate)(Instance) = need("fmi2Terminate");
    void (*free_instance)(Instance) = need("fmi2FreeInstance");
    if (terminate(c) > 1) die("fmi2Terminate failed", NULL);
    free_instance(c);
  } else {
    snprintf(resources, sizeof resources, "%s/resources/", dir);
    Instance (*instantiate_cs)(const char*, const char*, const char*, bool, bool, bool, bool, const unsigned*, size_t,
                               void*, void (*)(void*, int, const char*, const char*), void*) =
        cs ? need("fmi3InstantiateCoSimulation") : NULL;
    Instance (*instantiate_me)(const char*, const char*, const char*, bool, bool, void*,
                               void (*)(void*, int, const char*, const char*)) =
        cs ? NULL : need("fmi3InstantiateModelExchange");
    int (*enter)(Instance, bool, double, double, bool, double) = need("fmi3EnterInitializationMode");
    int (*exit_init)(Instance) = need("fmi3ExitInitializationMode");
    int (*set_real)(Instance, const unsigned*, size_t, const double*, size_t) = need("fmi3SetFloat64");
    int (*get_real)(Instance, const unsigned*, size_t, double*, size_t) = need("fmi3GetFloat64");
    Instance c = cs ? instantiate_cs("host", token, resources, false, false, false, false, NULL, 0, NULL, logger3, NULL)
                    : instantiate_me("host", token, resources, false, false, NULL, logger3);
    if (!c) die("instantiation failed", NULL);
    if (n_set && set_real(c, set_vr, (size_t)n_set, set_value, (size_t)n_set) > 1) die("fmi3SetFloat64 failed", NULL);
    if (enter(c, false, 0.0, 0.0, false, 0.0) > 1 || exit_init(c) > 1) die("initialisation failed", NULL);
    int (*do_step)(Instance, double, double, bool, bool*, bool*, bool*, double*) = cs ? need("fmi3DoStep") : NULL;
    int (*update)(Instance, bool*, bool*, bool*, bool*, bool*, double*) = cs ? NULL : need("fmi3UpdateDiscreteStates");
    int (*continuous)(Instance) = cs ? NULL : need("fmi3EnterContinuousTimeMode");
    int (*event_mode)(Instance) = cs ? NULL : need("fmi3EnterEventMode");
    Model m = {c, cs ? NULL : need("fmi3SetTime"), cs ? NULL : need("fmi3SetContinuousStates"),
               cs ? NULL : need("fmi3GetContinuousStates"), cs ? NULL : need("fmi3GetContinuousStateDerivatives"),
               n_states};
    int (*completed)(Instance, bool, bool*, bool*) = cs ? NULL : need("fmi3CompletedIntegratorStep");
    int (*count)(Instance, size_t*) = cs ? NULL : need("fmi3GetNumberOfContinuousStates");
    size_t counted = 0;
    if (!cs && (count(c, &counted) > 1 || counted != n_states)) die("the FMU's number of states is not its model description's", NULL);
    bool more = true, stop = false, nominals = false, changed = false, defined = false;
    double next = 0.0;
    for (long k = 0; k <= steps; ++k) {
      const double t = k * h;
      if (k > 0) {
        if (cs) {
          bool event = false, early = false;
          double last = 0.0;
          if (do_step(c, (k - 1) * h, h, true, &event, &stop, &early, &last) > 1) die("fmi3DoStep failed", NULL);
        } else {
          integrate(&m, (k - 1) * h, h, euler);
          bool enter_event = false, terminate = false;
          if (completed(c, true, &enter_event, &terminate) > 1) die("fmi3CompletedIntegratorStep failed", NULL);
        }
      }
      if (n_out && get_real(c, out_vr, (size_t)n_out, values, (size_t)n_out) > 1) die("fmi3GetFloat64 failed", NULL);
      printf("%.17g", t);
      for (int i = 0; i < n_out; ++i) printf(",%.17g", values[i]);
      printf("\n");
      if (!cs && (k == 0 || (defined && next <= t + 1e-9 * h))) {
        if (k > 0) event_mode(c);
        more = true;
        while (more) {
          if (update(c, &more, &stop, &nominals, &changed, &defined, &next) > 1) die("fmi3UpdateDiscreteStates failed", NULL);
        }
        continuous(c);
      }
    }
    int (*terminate)(Instance) = need("fmi3Terminate");
    void (*free_instance)(Instance) = need("fmi3FreeInstance");
    if (terminate(c) > 1) die("fmi3Terminate failed", NULL);
    free_instance(c);
  }
  dlclose(lib);
  return 0;
}
