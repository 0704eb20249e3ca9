/* The reference control law (see cadmus_fw/controller.h): configuration checks, the
 * register sets a cycle reads and writes, and the cycle itself. */
#include "cadmus_fw/controller.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "text.h"

static const char* const field_keys[CADMUS_FIELD_COUNT] = {"period_s",
                                                           "axes",
                                                           "sensor.register",
                                                           "sensor.encoding",
                                                           "sensor.scale",
                                                           "sensor.offset",
                                                           "reference",
                                                           "reference.value",
                                                           "reference.slope",
                                                           "reference.final",
                                                           "reference.register",
                                                           "reference.encoding",
                                                           "reference.scale",
                                                           "reference.offset",
                                                           "command.register",
                                                           "command.encoding",
                                                           "command.scale",
                                                           "command.offset",
                                                           "kp",
                                                           "ki",
                                                           "kd",
                                                           "derivative_filter_s",
                                                           "out_min",
                                                           "out_max"};

const char* cadmus_ctl_field_key(int field) {
  return field >= 0 && field < CADMUS_FIELD_COUNT ? field_keys[field] : "?";
}

static void codec_defaults(cadmus_codec* c) {
  c->encoding = CADMUS_ENCODING_SIGNED;
  c->reg = CADMUS_NO_REGISTER;
  c->offset = 0;
  c->scale = 1.0;
}

void cadmus_ctl_config_defaults(cadmus_ctl_config* cfg) {
  unsigned i;
  memset(cfg, 0, sizeof *cfg);
  for (i = 0; i < CADMUS_CTL_MAX_AXES; ++i) {
    cadmus_ctl_axis* a = &cfg->axes[i];
    codec_defaults(&a->sensor);
    codec_defaults(&a->reference_register);
    codec_defaults(&a->command);
    a->reference = CADMUS_REFERENCE_CONSTANT;
    a->ramp_final = NAN;
    a->out_min = -HUGE_VAL;
    a->out_max = HUGE_VAL;
  }
}

/* ---- validation ---------------------------------------------------------------- */

static int is_finite(double x) { return x == x && x - x == 0.0; }

static int fail(cadmus_ctl_problem* p, int axis, int field, const char* text) {
  cadmus_text t;
  p->axis = axis;
  p->field = field;
  cadmus_text_start(&t, p->text, sizeof p->text);
  cadmus_text_str(&t, text);
  return CADMUS_E_ARG;
}

/* The problem text for a register clash: "is register 10, also axis0's command". */
static int fail_clash(cadmus_ctl_problem* p, int axis, int field, unsigned reg, unsigned other,
                      const char* what) {
  cadmus_text t;
  fail(p, axis, field, "");
  cadmus_text_start(&t, p->text, sizeof p->text);
  cadmus_text_str(&t, "is register ");
  cadmus_text_uint(&t, reg);
  cadmus_text_str(&t, ", also axis");
  cadmus_text_uint(&t, other);
  cadmus_text_str(&t, what);
  return CADMUS_E_ARG;
}

/* Fields of one codec: register, encoding, scale, offset (consecutive in the enum). */
static int check_codec(const cadmus_codec* c, int axis, int first_field, int is_command,
                       cadmus_ctl_problem* p) {
  const unsigned last = c->encoding == CADMUS_ENCODING_FLOAT32 ? 24u : 25u;
  if (c->reg == CADMUS_NO_REGISTER) return fail(p, axis, first_field, "is not set");
  if (c->reg > last)
    return fail(
        p, axis, first_field,
        last == 24u ? "must be 0 .. 24 (float32 also uses the next register)" : "must be 0 .. 25");
  if ((unsigned)c->encoding > (unsigned)CADMUS_ENCODING_FLOAT32)
    return fail(p, axis, first_field + 1, "is not an encoding");
  if (is_command && c->encoding == CADMUS_ENCODING_COUNTER)
    return fail(p, axis, first_field + 1, "must not be counter (a sensor encoding)");
  if (c->encoding != CADMUS_ENCODING_FLOAT32 && (!is_finite(c->scale) || c->scale == 0.0))
    return fail(p, axis, first_field + 2, "must be finite and not 0");
  if (c->offset < -65535 || c->offset > 65535)
    return fail(p, axis, first_field + 3, "must be -65535 .. 65535");
  return CADMUS_OK;
}

static int check_reference(const cadmus_ctl_axis* a, int axis, cadmus_ctl_problem* p) {
  switch (a->reference) {
    case CADMUS_REFERENCE_CONSTANT:
      break;
    case CADMUS_REFERENCE_RAMP:
      if (!is_finite(a->ramp_slope_per_s))
        return fail(p, axis, CADMUS_FIELD_REFERENCE_SLOPE, "must be finite");
      if (!is_finite(a->ramp_final))
        return fail(p, axis, CADMUS_FIELD_REFERENCE_FINAL, "is not set (a ramp needs it)");
      break;
    case CADMUS_REFERENCE_REGISTER:
      return check_codec(&a->reference_register, axis, CADMUS_FIELD_REFERENCE_REGISTER, 0, p);
    default:
      return fail(p, axis, CADMUS_FIELD_REFERENCE, "is not a reference kind");
  }
  if (!is_finite(a->reference_value))
    return fail(p, axis, CADMUS_FIELD_REFERENCE_VALUE, "must be finite");
  return CADMUS_OK;
}

/* The engineering range a command encoding can carry, as [*lo, *hi]. */
static void command_range(const cadmus_codec* c, double* lo, double* hi) {
  double a, b;
  if (c->encoding == CADMUS_ENCODING_FLOAT32) {
    *lo = -FLT_MAX;
    *hi = FLT_MAX;
    return;
  }
  if (c->encoding == CADMUS_ENCODING_UNSIGNED) {
    a = cadmus_decode_unsigned(0, c->offset, c->scale);
    b = cadmus_decode_unsigned(65535, c->offset, c->scale);
  } else {
    a = -32768.0 * c->scale;
    b = 32767.0 * c->scale;
  }
  *lo = a < b ? a : b;
  *hi = a < b ? b : a;
}

static int check_law(const cadmus_ctl_axis* a, int axis, cadmus_ctl_problem* p) {
  double lo, hi;
  if (!is_finite(a->kp)) return fail(p, axis, CADMUS_FIELD_KP, "must be finite");
  if (!is_finite(a->ki)) return fail(p, axis, CADMUS_FIELD_KI, "must be finite");
  if (!is_finite(a->kd)) return fail(p, axis, CADMUS_FIELD_KD, "must be finite");
  if (!is_finite(a->derivative_filter_s) || a->derivative_filter_s < 0.0)
    return fail(p, axis, CADMUS_FIELD_DERIVATIVE_FILTER, "must be 0 or more");
  if (a->out_min != a->out_min) return fail(p, axis, CADMUS_FIELD_OUT_MIN, "is NaN");
  if (!(a->out_min < a->out_max))
    return fail(p, axis, CADMUS_FIELD_OUT_MAX, "must be above out_min");
  /* The limits are cut to the encoding's range; something must be left. */
  command_range(&a->command, &lo, &hi);
  if (a->out_min >= hi)
    return fail(p, axis, CADMUS_FIELD_OUT_MIN, "is above what the command encoding can carry");
  if (a->out_max <= lo)
    return fail(p, axis, CADMUS_FIELD_OUT_MAX, "is below what the command encoding can carry");
  return CADMUS_OK;
}

static unsigned codec_width(const cadmus_codec* c) {
  return c->encoding == CADMUS_ENCODING_FLOAT32 ? 2u : 1u;
}

static int overlaps(const cadmus_codec* a, const cadmus_codec* b) {
  return a->reg < b->reg + codec_width(b) && b->reg < a->reg + codec_width(a);
}

/* A command register may be written by one axis only and never read. */
static int check_clashes(const cadmus_ctl_config* cfg, int axis, cadmus_ctl_problem* p) {
  const cadmus_codec* cmd = &cfg->axes[axis].command;
  int other;
  for (other = 0; other < (int)cfg->n_axes; ++other) {
    const cadmus_ctl_axis* o = &cfg->axes[other];
    if (other < axis && overlaps(cmd, &o->command))
      return fail_clash(p, axis, CADMUS_FIELD_COMMAND_REGISTER, cmd->reg, (unsigned)other,
                        "'s command");
    if (overlaps(cmd, &o->sensor))
      return fail_clash(p, axis, CADMUS_FIELD_COMMAND_REGISTER, cmd->reg, (unsigned)other,
                        "'s sensor (a command register is written, never read)");
    if (o->reference == CADMUS_REFERENCE_REGISTER && overlaps(cmd, &o->reference_register))
      return fail_clash(p, axis, CADMUS_FIELD_COMMAND_REGISTER, cmd->reg, (unsigned)other,
                        "'s reference (a command register is written, never read)");
  }
  return CADMUS_OK;
}

int cadmus_ctl_validate(const cadmus_ctl_config* cfg, cadmus_ctl_problem* p) {
  int i, rc;
  if (!is_finite(cfg->period_s) || cfg->period_s <= 0.0)
    return fail(p, -1, CADMUS_FIELD_PERIOD, "must be a positive number of seconds");
  if (cfg->n_axes < 1 || cfg->n_axes > CADMUS_CTL_MAX_AXES)
    return fail(p, -1, CADMUS_FIELD_AXES, "must be 1 .. 8 (no axis configured?)");
  for (i = 0; i < (int)cfg->n_axes; ++i) {
    const cadmus_ctl_axis* a = &cfg->axes[i];
    rc = check_codec(&a->sensor, i, CADMUS_FIELD_SENSOR_REGISTER, 0, p);
    if (rc == CADMUS_OK) rc = check_reference(a, i, p);
    if (rc == CADMUS_OK) rc = check_codec(&a->command, i, CADMUS_FIELD_COMMAND_REGISTER, 1, p);
    if (rc == CADMUS_OK) rc = check_law(a, i, p);
    if (rc != CADMUS_OK) return rc;
  }
  for (i = 0; i < (int)cfg->n_axes; ++i) {
    rc = check_clashes(cfg, i, p);
    if (rc != CADMUS_OK) return rc;
  }
  return CADMUS_OK;
}

/* ---- init ---------------------------------------------------------------------- */

static void add_register(uint8_t* set, uint8_t* n, uint8_t reg) {
  unsigned i;
  for (i = 0; i < *n; ++i)
    if (set[i] == reg) return;
  set[(*n)++] = reg;
}

static void add_codec(uint8_t* set, uint8_t* n, const cadmus_codec* c) {
  add_register(set, n, c->reg);
  if (c->encoding == CADMUS_ENCODING_FLOAT32) add_register(set, n, (uint8_t)(c->reg + 1u));
}

static int init_pid(cadmus_ctl* ctl, int axis, cadmus_ctl_problem* p) {
  const cadmus_ctl_axis* a = &ctl->config.axes[axis];
  cadmus_pid_params params;
  double lo, hi;
  command_range(&a->command, &lo, &hi);
  params.kp = a->kp;
  params.ki = a->ki;
  params.kd = a->kd;
  params.sample_time_s = ctl->config.period_s;
  params.derivative_filter_s = a->derivative_filter_s;
  params.out_min = a->out_min > lo ? a->out_min : lo;
  params.out_max = a->out_max < hi ? a->out_max : hi;
  /* cadmus_ctl_validate has checked everything cadmus_pid_init checks */
  if (cadmus_pid_init(&ctl->pid[axis], &params) != CADMUS_OK)
    return fail(p, axis, CADMUS_FIELD_OUT_MAX, "is not a usable limit");
  return CADMUS_OK;
}

static void format_problem(const cadmus_ctl_problem* p, char* message, size_t cap) {
  cadmus_text t;
  cadmus_text_start(&t, message, cap);
  if (p->axis >= 0) {
    cadmus_text_str(&t, "axis");
    cadmus_text_uint(&t, (uint32_t)p->axis);
    cadmus_text_str(&t, ".");
  }
  cadmus_text_str(&t, cadmus_ctl_field_key(p->field));
  cadmus_text_str(&t, " ");
  cadmus_text_str(&t, p->text);
}

int cadmus_ctl_init(cadmus_ctl* ctl, const cadmus_ctl_config* cfg, char* message, size_t cap) {
  cadmus_ctl_problem problem;
  int i, rc = cadmus_ctl_validate(cfg, &problem);
  memset(ctl, 0, sizeof *ctl);
  ctl->config = *cfg;
  for (i = 0; rc == CADMUS_OK && i < (int)cfg->n_axes; ++i) {
    const cadmus_ctl_axis* a = &cfg->axes[i];
    rc = init_pid(ctl, i, &problem);
    add_codec(ctl->reads, &ctl->n_reads, &a->sensor);
    if (a->reference == CADMUS_REFERENCE_REGISTER)
      add_codec(ctl->reads, &ctl->n_reads, &a->reference_register);
    add_codec(ctl->writes, &ctl->n_writes, &a->command);
  }
  if (rc != CADMUS_OK) {
    format_problem(&problem, message, cap);
    ctl->config.n_axes = 0; /* unusable: a cycle does nothing */
    ctl->n_reads = ctl->n_writes = 0;
  }
  return rc;
}

/* ---- the cycle ----------------------------------------------------------------- */

static double decode(const cadmus_codec* c, const uint16_t* raw, cadmus_counter_track* track) {
  const uint16_t r = raw[c->reg];
  switch (c->encoding) {
    case CADMUS_ENCODING_UNSIGNED:
      return cadmus_decode_unsigned(r, c->offset, c->scale);
    case CADMUS_ENCODING_COUNTER:
      /* The first reading counts from 0 as a signed 16-bit value; later ones add the
       * difference modulo 2^16. */
      track->count += track->started ? cadmus_counter_difference(r, track->last_raw)
                                     : cadmus_counter_difference(r, 0);
      track->last_raw = r;
      track->started = 1;
      return (double)track->count * c->scale;
    case CADMUS_ENCODING_FLOAT32:
      return (double)cadmus_decode_float32(r, raw[c->reg + 1u]);
    default:
      return cadmus_decode_signed(r, c->scale);
  }
}

/* Returns 1 when the encoding had to saturate. */
static int encode(const cadmus_codec* c, double value, uint16_t* raw) {
  int saturated = 0;
  switch (c->encoding) {
    case CADMUS_ENCODING_UNSIGNED:
      raw[c->reg] = cadmus_encode_unsigned(value, c->offset, c->scale, &saturated);
      break;
    case CADMUS_ENCODING_FLOAT32:
      cadmus_encode_float32((float)value, &raw[c->reg], &raw[c->reg + 1u]);
      break;
    default:
      raw[c->reg] = cadmus_encode_signed(value, c->scale, &saturated);
      break;
  }
  return saturated;
}

static double reference_at(cadmus_ctl* ctl, int axis, uint32_t k, const uint16_t* raw) {
  const cadmus_ctl_axis* a = &ctl->config.axes[axis];
  double r;
  switch (a->reference) {
    case CADMUS_REFERENCE_RAMP:
      /* t_k = k T from the integer cycle count, never a summed float */
      r = a->reference_value + a->ramp_slope_per_s * ((double)k * ctl->config.period_s);
      if ((a->ramp_slope_per_s > 0.0 && r > a->ramp_final) ||
          (a->ramp_slope_per_s < 0.0 && r < a->ramp_final))
        r = a->ramp_final;
      return r;
    case CADMUS_REFERENCE_REGISTER:
      return decode(&a->reference_register, raw, &ctl->reference_counts[axis]);
    default:
      return a->reference_value;
  }
}

void cadmus_ctl_cycle(cadmus_ctl* ctl, const uint16_t* sensor_raw_by_register,
                      uint16_t* command_raw_by_register) {
  const uint32_t k = ctl->cycle;
  int i;
  for (i = 0; i < (int)ctl->config.n_axes; ++i) {
    const cadmus_ctl_axis* a = &ctl->config.axes[i];
    cadmus_ctl_sample* s = &ctl->last[i];
    s->measurement = decode(&a->sensor, sensor_raw_by_register, &ctl->sensor_counts[i]);
    s->reference = reference_at(ctl, i, k, sensor_raw_by_register);
    s->command = cadmus_pid_update(&ctl->pid[i], s->reference, s->measurement);
    ctl->saturated += (uint32_t)encode(&a->command, s->command, command_raw_by_register);
  }
  ctl->cycle = k + 1u;
}
