/* The C interface between a compiled plant (a shared object generated from a
 * plant.yaml by `cadmus build`) and the program that loads it. C, so that the
 * boundary does not depend on the C++ ABI of whoever compiled either side. */
#ifndef CADMUS_PLANT_ABI_H
#define CADMUS_PLANT_ABI_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CADMUS_PLANT_ABI_VERSION 2u
#define CADMUS_PLANT_ENTRY "cadmus_plant_entry"

/* What a declared name is. */
enum cadmus_kind {
  CADMUS_STATE = 0,
  CADMUS_INPUT = 1,
  CADMUS_DISTURBANCE = 2,
  CADMUS_PARAMETER = 3,
  CADMUS_CONSTANT = 4,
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

  void* (*create)(void);
  void (*destroy)(void* plant);
  /* States, variables, models, step index and solver history to their initial
   * values; parameters, inputs and disturbances keep what was set. */
  void (*reset)(void* plant);
  /* One sampling period. Returns -1, or the index (in state order) of the
   * first state that is not finite afterwards. Allocation-free. */
  int32_t (*step)(void* plant);
  /* Storage of variable i: `length` values of its type. */
  void* (*address)(void* plant, uint32_t variable);
  /* The states as they were before the last step (all finite if step() said so). */
  const double* (*previous_states)(const void* plant);
  int64_t (*step_index)(const void* plant);
  /* The outputs again from the present states, inputs and parameters: after
   * values were set between steps, so that what is read (the first record)
   * agrees with them. */
  void (*refresh_outputs)(void* plant);
} cadmus_plant_abi;

/* Every compiled plant exports this one symbol. */
typedef const cadmus_plant_abi* (*cadmus_plant_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif
