/* The C interface between a compiled plant (a shared object generated from a
 * plant.yaml by `cadmus build`) and the program that loads it. C, so that the
 * boundary does not depend on the C++ ABI of whoever compiled either side.
 *
 * No C++ exception crosses it: every entry point that runs the plant's code
 * catches everything and returns a status; the message of a failure is read
 * with last_error(). */
#ifndef CADMUS_PLANT_ABI_H
#define CADMUS_PLANT_ABI_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Version 3: status codes, last_error, states_edited. Version 4: the plant as
 * a continuous-time model (state_count to end_period), appended so that the
 * fields of version 3 keep their places. Every version keeps abi_version and
 * name as the first two fields, so that a loader can name a plant built for
 * another version when it refuses it. */
#define CADMUS_PLANT_ABI_VERSION 4u
#define CADMUS_PLANT_ENTRY "cadmus_plant_entry"

/* What an entry point returns. */
enum cadmus_plant_status {
  CADMUS_PLANT_OK = 0,
  /* The plant's code threw (a model refused its parameters, an equation
   * called something that throws, memory ran out): last_error() says what. */
  CADMUS_PLANT_FAILED = 1,
  /* step() only: a state is not finite after the step. */
  CADMUS_PLANT_NON_FINITE = 2
};

/* What a declared name is. */
enum cadmus_kind {
  CADMUS_STATE = 0,
  CADMUS_INPUT = 1,
  CADMUS_DISTURBANCE = 2,
  CADMUS_PARAMETER = 3,
  CADMUS_CONSTANT = 4, /* compiled in: its storage is read-only */
  CADMUS_VARIABLE = 5,
  CADMUS_OUTPUT = 6
};

/* How its value is stored. */
enum cadmus_type {
  CADMUS_F32 = 0,
  CADMUS_F64 = 1,
  CADMUS_I8 = 2,
  CADMUS_I16 = 3,
  CADMUS_I32 = 4,
  CADMUS_I64 = 5,
  CADMUS_U8 = 6,
  CADMUS_U16 = 7,
  CADMUS_U32 = 8,
  CADMUS_U64 = 9
};

typedef struct {
  const char* name;
  const char* unit;   /* "" when none was declared */
  int32_t kind;       /* enum cadmus_kind */
  int32_t type;       /* enum cadmus_type */
  uint32_t length;    /* 1 for a scalar, N for an array */
  double min;         /* allowed range of an input; -inf/+inf otherwise */
  double max;
} cadmus_variable_info;

typedef struct {
  uint32_t abi_version; /* CADMUS_PLANT_ABI_VERSION */
  const char* name;
  const char* description;
  const char* solver;       /* "euler", "heun", "rk4", "abm4" or "none" */
  double sample_time_s;     /* one step() advances time by this much */
  uint32_t substeps;        /* solver steps per sample */
  uint32_t variable_count;
  const cadmus_variable_info* variables;

  /* The message of the last call on this thread that returned CADMUS_PLANT_FAILED
   * (as errno is kept): "" when there was none. Valid until the next failing
   * call on this thread. */
  const char* (*last_error)(void);

  /* A new instance in *plant, its outputs computed; *plant is null on failure. */
  int32_t (*create)(void** plant);
  void (*destroy)(void* plant); /* never fails */
  /* States, variables, models, step index and solver history to their initial
   * values; parameters, inputs and disturbances keep what was set. On failure
   * (a model refused the parameters) the plant is left as it was. */
  int32_t (*reset)(void* plant);
  /* One sampling period. CADMUS_PLANT_NON_FINITE puts the index (in state order)
   * of the first state that is not finite in *state. Allocation-free. */
  int32_t (*step)(void* plant, int32_t* state);
  /* Storage of variable i: `length` values of its type (read-only for a constant). */
  void* (*address)(void* plant, uint32_t variable);
  /* The states as they were before the last step (all finite if step() said so). */
  const double* (*previous_states)(const void* plant);
  int64_t (*step_index)(const void* plant);
  /* The outputs again from the present states, inputs and parameters: after
   * values were set between steps, so that what is read (the first record)
   * agrees with them. */
  int32_t (*refresh_outputs)(void* plant);
  /* States were written from outside between steps (a monitor command, a
   * scenario event, a program): a multistep solver's history no longer
   * describes them, so it starts again, and the outputs are recomputed. */
  int32_t (*states_edited)(void* plant);

  /* Version 4: the plant for a host that integrates its states itself (an
   * exported FMU's Model Exchange interface, docs/fmi.md "Export"); step() is
   * begin_period, the plant's solver over the period, end_period. The states
   * are the first state_count variables (doubles). In the table of an
   * imported FMU the three functions are null: it is never exported again. */
  uint32_t state_count;
  /* 1 when the plant has pre_solve or post_solve, which run only at the
   * sampling instants (begin_period, end_period); 0 when its equations are
   * its derivatives alone. */
  uint32_t sampled;
  /* The derivatives at the present states, inputs and parameters at time t,
   * into dxdt (state_count values), inputs clamped to their range first as
   * step() clamps them; the outputs are recomputed at t as well. */
  int32_t (*derivatives)(void* plant, double t, double* dxdt);
  /* The start of a period at t = step_index * sample_time_s: inputs clamped,
   * the previous states kept, pre_solve, the outputs. */
  int32_t (*begin_period)(void* plant);
  /* The end of a period: step_index + 1, post_solve, the outputs; like
   * step(), CADMUS_PLANT_NON_FINITE with the first state not finite. */
  int32_t (*end_period)(void* plant, int32_t* state);
} cadmus_plant_abi;

/* Every compiled plant exports this one symbol. */
typedef const cadmus_plant_abi* (*cadmus_plant_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif
