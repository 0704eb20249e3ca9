/* The reference control law, one cycle at a time: decode sensors, form references, run a
 * PID per axis, encode commands. Pure computation, usable in-process (docs/firmware.md). */
#ifndef CADMUS_FW_CONTROLLER_H
#define CADMUS_FW_CONTROLLER_H

#include <stddef.h>
#include <stdint.h>

#include "cadmus_fw/common.h"
#include "cadmus_fw/encoding.h"
#include "cadmus_fw/pid.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CADMUS_CTL_MAX_AXES 8
#define CADMUS_NO_REGISTER 0xFFu /* a codec whose register is not set */

/* Where an engineering value sits in the registers and how it is encoded. */
typedef struct cadmus_codec {
  cadmus_encoding encoding;
  uint8_t reg;    /* 0 .. 25 (float32: 0 .. 24, it also uses reg + 1) */
  int32_t offset; /* unsigned only: the raw value of engineering 0 */
  double scale;   /* engineering units per raw unit; not used by float32 */
} cadmus_codec;

typedef enum cadmus_reference_kind {
  CADMUS_REFERENCE_CONSTANT = 0, /* r = reference_value */
  CADMUS_REFERENCE_RAMP = 1,     /* r = reference_value + slope k T, stopping at ramp_final */
  CADMUS_REFERENCE_REGISTER = 2  /* r read from reference_register each cycle */
} cadmus_reference_kind;

typedef struct cadmus_ctl_axis {
  cadmus_codec sensor;
  cadmus_reference_kind reference;
  double reference_value;  /* constant: the setpoint; ramp: the value at cycle 0 */
  double ramp_slope_per_s; /* ramp: reference units per second */
  double ramp_final;       /* ramp: where it stops; NaN (the default) = not set */
  cadmus_codec reference_register;
  cadmus_codec command;       /* counter is not a command encoding */
  double kp, ki, kd;          /* as cadmus_pid_params */
  double derivative_filter_s; /* Tf; 0 = unfiltered */
  double out_min, out_max;    /* command limits, engineering units */
} cadmus_ctl_axis;

typedef struct cadmus_ctl_config {
  double period_s; /* T: the sampling period the simulator steps per cycle */
  uint8_t n_axes;  /* 1 .. CADMUS_CTL_MAX_AXES */
  cadmus_ctl_axis axes[CADMUS_CTL_MAX_AXES];
} cadmus_ctl_config;

/* The fields a validation problem can point at (cadmus_ctl_field_key names them). */
typedef enum cadmus_ctl_field {
  CADMUS_FIELD_PERIOD = 0,
  CADMUS_FIELD_AXES,
  CADMUS_FIELD_SENSOR_REGISTER,
  CADMUS_FIELD_SENSOR_ENCODING,
  CADMUS_FIELD_SENSOR_SCALE,
  CADMUS_FIELD_SENSOR_OFFSET,
  CADMUS_FIELD_REFERENCE,
  CADMUS_FIELD_REFERENCE_VALUE,
  CADMUS_FIELD_REFERENCE_SLOPE,
  CADMUS_FIELD_REFERENCE_FINAL,
  CADMUS_FIELD_REFERENCE_REGISTER,
  CADMUS_FIELD_REFERENCE_ENCODING,
  CADMUS_FIELD_REFERENCE_SCALE,
  CADMUS_FIELD_REFERENCE_OFFSET,
  CADMUS_FIELD_COMMAND_REGISTER,
  CADMUS_FIELD_COMMAND_ENCODING,
  CADMUS_FIELD_COMMAND_SCALE,
  CADMUS_FIELD_COMMAND_OFFSET,
  CADMUS_FIELD_KP,
  CADMUS_FIELD_KI,
  CADMUS_FIELD_KD,
  CADMUS_FIELD_DERIVATIVE_FILTER,
  CADMUS_FIELD_OUT_MIN,
  CADMUS_FIELD_OUT_MAX,
  CADMUS_FIELD_COUNT
} cadmus_ctl_field;

typedef struct cadmus_ctl_problem {
  int axis;       /* the axis, or -1 for period_s and the axis count */
  int field;      /* a cadmus_ctl_field */
  char text[128]; /* a predicate that follows the key: "must be 0 .. 25", "is not set" */
} cadmus_ctl_problem;

/* The config-file key of a field: "period_s", "axes", "sensor.register", "kp", ... */
const char* cadmus_ctl_field_key(int field);

/* Fills cfg with the defaults: no axes, period 0 (must be set), every codec signed with
 * scale 1 and no register, constant reference 0, zero gains, no filter, no limits. */
void cadmus_ctl_config_defaults(cadmus_ctl_config* cfg);

/* Checks cfg; on the first problem fills *problem and returns CADMUS_E_ARG. */
int cadmus_ctl_validate(const cadmus_ctl_config* cfg, cadmus_ctl_problem* problem);

/* What one axis saw and did in the last cycle, engineering units. */
typedef struct cadmus_ctl_sample {
  double reference, measurement, command;
} cadmus_ctl_sample;

typedef struct cadmus_counter_track {
  int64_t count;     /* counts accumulated from the differences */
  uint16_t last_raw; /* the previous reading */
  int started;
} cadmus_counter_track;

typedef struct cadmus_ctl {
  cadmus_ctl_config config;
  cadmus_pid pid[CADMUS_CTL_MAX_AXES];
  cadmus_counter_track sensor_counts[CADMUS_CTL_MAX_AXES];
  cadmus_counter_track reference_counts[CADMUS_CTL_MAX_AXES];
  uint8_t n_reads; /* the registers a cycle needs, first use first */
  uint8_t reads[CADMUS_REGISTER_COUNT];
  uint8_t n_writes; /* the registers a cycle writes, axis order */
  uint8_t writes[CADMUS_REGISTER_COUNT];
  uint32_t cycle;     /* k: cycles computed so far */
  uint32_t saturated; /* commands the encoding had to saturate */
  cadmus_ctl_sample last[CADMUS_CTL_MAX_AXES];
} cadmus_ctl;

/* Validates cfg and prepares ctl at cycle 0. Each PID's limits are out_min/out_max cut
 * to what the command encoding can carry, so anti-windup acts where the register
 * saturates. On CADMUS_E_ARG, message (if not NULL) holds "key problem", for example
 * "axis1.command.register is register 10, also axis0's command". */
int cadmus_ctl_init(cadmus_ctl* ctl, const cadmus_ctl_config* cfg, char* message, size_t cap);

/* One controller cycle k = ctl->cycle, then k + 1. sensor_raw_by_register[n] is register
 * n's raw value after k steps (only the registers in ctl->reads are looked at); the
 * commands computed from them go to command_raw_by_register[n] for the registers in
 * ctl->writes (the others are left as they are). Writing those commands makes the
 * simulator take step k -> k + 1. No allocation, no I/O. */
void cadmus_ctl_cycle(cadmus_ctl* ctl, const uint16_t* sensor_raw_by_register,
                      uint16_t* command_raw_by_register);

#ifdef __cplusplus
}
#endif

#endif
