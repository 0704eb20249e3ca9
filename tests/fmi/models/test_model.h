/* The test FMUs' models: each tests/fmi/models/<name>.c fills this table and
 * these functions; fmu_framework.c turns them into an FMI 2.0 or 3.0 binary
 * (FMI_VERSION), describe.c into its modelDescription.xml. A value reference
 * is a variable's index in VARS; every value is held as a double. */
#ifndef CADMUS_TEST_MODEL_H
#define CADMUS_TEST_MODEL_H

#include <stddef.h>

typedef enum { T_REAL, T_INT, T_BOOL } VarType;
typedef enum { C_PARAMETER, C_INPUT, C_OUTPUT, C_LOCAL, C_INDEPENDENT } VarCausality;
typedef enum { V_CONSTANT, V_FIXED, V_TUNABLE, V_DISCRETE, V_CONTINUOUS } VarVariability;

typedef struct {
  const char* name;
  VarType type;
  VarCausality causality;
  VarVariability variability;
  int has_start;
  double start;
  double min, max; /* min > max: no range */
  const char* unit;
  int derivative_of; /* the state's value reference, or -1 */
} VarDef;

#define MAX_VARS 32

typedef struct Model {
  double v[MAX_VARS];
  double time;
  int states_changed; /* set by model_event when it changed a state */
  void* host;         /* the framework's instance, for logging */
} Model;

extern const char* const MODEL_NAME;
extern const char* const MODEL_TOKEN;
extern const VarDef VARS[];
extern const int N_VARS;
extern const int STATES[]; /* value references of the continuous states */
extern const int N_STATES;
extern const int N_INDICATORS;
/* FMI 3 names each event indicator by a variable: the value reference of one
 * whose value is the indicator (at least one entry, unused without indicators). */
extern const int INDICATOR_VARS[];
extern const int HAS_ME, HAS_CS;
extern const double DEFAULT_STEP;

/* Outputs and locals from the states, inputs and parameters at m->time. */
void model_outputs(Model* m);
/* 0 on success; -1 after logging the error (the framework returns Error). */
int model_derivatives(Model* m, double* dx);
void model_indicators(Model* m, double* z);
/* The discrete update at m->time; returns 1 and sets *next when another time
 * event follows. */
int model_event(Model* m, double* next);
/* Co-Simulation: one communication step, or 0 to let the framework integrate
 * the ME equations (RK4, 100 substeps, events at substep ends). */
int model_do_step(Model* m, double h);

/* The framework's logger, for the model's messages. */
void model_log(Model* m, int error, const char* message);

#endif
