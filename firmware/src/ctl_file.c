/* Reference controller configuration (see cadmus_fw/ctl_file.h): a table of keys, one
 * parser per value type, and messages that say source:line. */
#include "cadmus_fw/ctl_file.h"

#include <stdlib.h>
#include <string.h>

#include "text.h"

enum global_key {
  G_TRANSPORT,
  G_DEVICE,
  G_BAUD,
  G_PARITY,
  G_STOP_BITS,
  G_HOST,
  G_PORT,
  G_TIMEOUT,
  G_RETRIES,
  G_SEQUENCE,
  G_CYCLES,
  G_LOG,
  G_PERIOD,
  G_COUNT
};

static const char* const global_keys[G_COUNT] = {
    "transport",  "device",  "baud",     "parity", "stop_bits", "host",    "port",
    "timeout_ms", "retries", "sequence", "cycles", "log",       "period_s"};

typedef char global_keys_fit[G_COUNT <= CADMUS_CTL_GLOBAL_KEYS ? 1 : -1];

#define VALUE_MAX 255u

/* One assignment being applied: where it came from, for messages. */
typedef struct assignment {
  cadmus_ctl_file* f;
  uint8_t source; /* 1-based index into f->sources */
  uint32_t line;
  const char* key; /* NUL-terminated copies */
  const char* value;
  cadmus_text* message;
} assignment;

void cadmus_ctl_file_init(cadmus_ctl_file* f) {
  memset(f, 0, sizeof *f);
  cadmus_ctl_config_defaults(&f->control);
  f->link.transport = CADMUS_TRANSPORT_SERIAL;
  f->link.baud = 115200u;
  f->link.parity = 'n';
  f->link.stop_bits = 1u;
  memcpy(f->link.host, "127.0.0.1", sizeof "127.0.0.1");
  f->link.retries = 3u;
  f->link.first_sequence = 1u;
}

/* ---- messages ------------------------------------------------------------------ */

/* "source:line: ", or "source: " for a key never set (the first source is named). */
static void where(cadmus_text* t, const cadmus_ctl_file* f, cadmus_key_origin at) {
  if (at.source == 0) {
    if (f->n_sources == 0) return;
    at.source = 1u;
    at.line = 0;
  }
  cadmus_text_str(t, f->sources[at.source - 1u]);
  if (at.line > 0) {
    cadmus_text_str(t, ":");
    cadmus_text_uint(t, at.line);
  }
  cadmus_text_str(t, ": ");
}

/* "source:line: " followed by the three parts. */
static int complain(const assignment* a, const char* first, const char* second, const char* third) {
  cadmus_key_origin at;
  at.source = a->source;
  at.line = a->line;
  where(a->message, a->f, at);
  cadmus_text_str(a->message, first);
  cadmus_text_str(a->message, second);
  cadmus_text_str(a->message, third);
  return CADMUS_E_ARG;
}

/* "'key' needs <what>, got 'value'" */
static int bad_value(const assignment* a, const char* what) {
  cadmus_text* t = a->message;
  complain(a, "'", a->key, "' needs ");
  cadmus_text_str(t, what);
  cadmus_text_str(t, ", got '");
  cadmus_text_str(t, a->value);
  cadmus_text_str(t, "'");
  return CADMUS_E_ARG;
}

/* ---- value parsers ------------------------------------------------------------- */

static int parse_uint(const char* s, uint32_t lo, uint32_t hi, uint32_t* out) {
  uint64_t v = 0;
  if (*s == '\0') return 0;
  for (; *s != '\0'; ++s) {
    if (*s < '0' || *s > '9') return 0;
    v = v * 10u + (uint64_t)(*s - '0');
    if (v > hi) return 0; /* also stops before 64 bits could overflow */
  }
  if (v < lo) return 0;
  *out = (uint32_t)v;
  return 1;
}

static int parse_int(const char* s, int32_t lo, int32_t hi, int32_t* out) {
  uint32_t magnitude;
  const int negative = *s == '-';
  if (*s == '-' || *s == '+') ++s;
  if (!parse_uint(s, 0u, 2147483647u, &magnitude)) return 0;
  *out = negative ? -(int32_t)magnitude : (int32_t)magnitude;
  return *out >= lo && *out <= hi;
}

static int parse_double(const char* s, double* out) {
  char* end;
  double v = strtod(s, &end);
  if (end == s || *end != '\0' || v != v || v - v != 0.0) return 0;
  *out = v;
  return 1;
}

/* Index of s in words[0 .. n-1], or -1. */
static int parse_word(const char* s, const char* const* words, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (strcmp(s, words[i]) == 0) return i;
  return -1;
}

static int set_string(const assignment* a, char* dst, size_t cap) {
  size_t n = strlen(a->value);
  if (n >= cap) return bad_value(a, "a shorter value");
  memcpy(dst, a->value, n + 1u);
  return CADMUS_OK;
}

static int set_uint(const assignment* a, uint32_t lo, uint32_t hi, const char* what,
                    uint32_t* out) {
  return parse_uint(a->value, lo, hi, out) ? CADMUS_OK : bad_value(a, what);
}

static int set_double(const assignment* a, double* out) {
  return parse_double(a->value, out) ? CADMUS_OK : bad_value(a, "a finite number");
}

/* ---- global keys --------------------------------------------------------------- */

static int set_link_word(const assignment* a, int key) {
  static const char* const transports[] = {"serial", "udp"};
  static const char* const parities[] = {"none", "even", "odd"};
  cadmus_link_config* link = &a->f->link;
  int i;
  if (key == G_TRANSPORT) {
    i = parse_word(a->value, transports, 2);
    if (i < 0) return bad_value(a, "serial or udp");
    link->transport = (cadmus_transport)i;
  } else {
    i = parse_word(a->value, parities, 3);
    if (i < 0) return bad_value(a, "none, even or odd");
    link->parity = "neo"[i];
  }
  return CADMUS_OK;
}

static int set_global(const assignment* a, int key) {
  cadmus_link_config* link = &a->f->link;
  uint32_t v = 0;
  int rc;
  switch (key) {
    case G_TRANSPORT:
    case G_PARITY:
      return set_link_word(a, key);
    case G_DEVICE:
      return set_string(a, link->device, sizeof link->device);
    case G_HOST:
      return set_string(a, link->host, sizeof link->host);
    case G_LOG:
      return set_string(a, link->log, sizeof link->log);
    case G_PERIOD:
      return set_double(a, &a->f->control.period_s);
    case G_BAUD:
      return set_uint(a, 50u, 4000000u, "a baud rate 50 .. 4000000", &link->baud);
    case G_TIMEOUT:
      return set_uint(a, 1u, 600000u, "milliseconds 1 .. 600000", &link->timeout_ms);
    case G_SEQUENCE:
      return set_uint(a, 1u, 4294967295u, "1 .. 4294967295", &link->first_sequence);
    case G_CYCLES:
      return set_uint(a, 0u, 4294967295u, "a count (0 = no limit)", &link->cycles);
    case G_STOP_BITS:
      rc = set_uint(a, 1u, 2u, "1 or 2", &v);
      link->stop_bits = (uint8_t)v;
      break;
    case G_PORT:
      rc = set_uint(a, 1u, 65535u, "a port 1 .. 65535", &v);
      link->port = (uint16_t)v;
      break;
    case G_RETRIES:
      rc = set_uint(a, 0u, 100u, "0 .. 100", &v);
      link->retries = (uint8_t)v;
      break;
    default:
      rc = CADMUS_E_ARG;
      break;
  }
  return rc;
}

/* ---- axis keys ----------------------------------------------------------------- */

static int set_register(const assignment* a, cadmus_codec* c) {
  uint32_t v;
  if (!parse_uint(a->value, 0u, CADMUS_REGISTER_COUNT - 1u, &v))
    return bad_value(a, "a register 0 .. 25");
  c->reg = (uint8_t)v;
  return CADMUS_OK;
}

static int set_encoding(const assignment* a, cadmus_codec* c) {
  static const char* const names[] = {"unsigned", "signed", "counter", "float32"};
  int i = parse_word(a->value, names, 4);
  if (i < 0) return bad_value(a, "unsigned, signed, counter or float32");
  c->encoding = (cadmus_encoding)i;
  return CADMUS_OK;
}

static int set_offset(const assignment* a, cadmus_codec* c) {
  return parse_int(a->value, -65535, 65535, &c->offset)
             ? CADMUS_OK
             : bad_value(a, "an integer -65535 .. 65535");
}

/* The four codec keys sit in the same order after each codec's register field. */
static int set_codec(const assignment* a, cadmus_codec* c, int which) {
  switch (which) {
    case 0:
      return set_register(a, c);
    case 1:
      return set_encoding(a, c);
    case 2:
      return set_double(a, &c->scale);
    default:
      return set_offset(a, c);
  }
}

static int set_reference_kind(const assignment* a, cadmus_ctl_axis* x) {
  static const char* const kinds[] = {"constant", "ramp", "register"};
  int i = parse_word(a->value, kinds, 3);
  if (i < 0) return bad_value(a, "constant, ramp or register");
  x->reference = (cadmus_reference_kind)i;
  return CADMUS_OK;
}

static int set_axis(const assignment* a, cadmus_ctl_axis* x, int field) {
  if (field >= CADMUS_FIELD_SENSOR_REGISTER && field <= CADMUS_FIELD_SENSOR_OFFSET)
    return set_codec(a, &x->sensor, field - CADMUS_FIELD_SENSOR_REGISTER);
  if (field >= CADMUS_FIELD_REFERENCE_REGISTER && field <= CADMUS_FIELD_REFERENCE_OFFSET)
    return set_codec(a, &x->reference_register, field - CADMUS_FIELD_REFERENCE_REGISTER);
  if (field >= CADMUS_FIELD_COMMAND_REGISTER && field <= CADMUS_FIELD_COMMAND_OFFSET)
    return set_codec(a, &x->command, field - CADMUS_FIELD_COMMAND_REGISTER);
  switch (field) {
    case CADMUS_FIELD_REFERENCE:
      return set_reference_kind(a, x);
    case CADMUS_FIELD_REFERENCE_VALUE:
      return set_double(a, &x->reference_value);
    case CADMUS_FIELD_REFERENCE_SLOPE:
      return set_double(a, &x->ramp_slope_per_s);
    case CADMUS_FIELD_REFERENCE_FINAL:
      return set_double(a, &x->ramp_final);
    case CADMUS_FIELD_KP:
      return set_double(a, &x->kp);
    case CADMUS_FIELD_KI:
      return set_double(a, &x->ki);
    case CADMUS_FIELD_KD:
      return set_double(a, &x->kd);
    case CADMUS_FIELD_DERIVATIVE_FILTER:
      return set_double(a, &x->derivative_filter_s);
    case CADMUS_FIELD_OUT_MIN:
      return set_double(a, &x->out_min);
    default:
      return set_double(a, &x->out_max);
  }
}

/* ---- one assignment ------------------------------------------------------------ */

/* Records where a key was set; a second setting in the same source is an error. */
static int claim(const assignment* a, cadmus_key_origin* origin) {
  if (origin->source == a->source) {
    complain(a, "'", a->key, "' is already set on line ");
    cadmus_text_uint(a->message, origin->line);
    return CADMUS_E_ARG;
  }
  origin->source = a->source;
  origin->line = a->line;
  return CADMUS_OK;
}

static int apply_axis_key(const assignment* a, uint32_t axis, const char* rest) {
  cadmus_ctl_file* f = a->f;
  int field;
  for (field = CADMUS_FIELD_SENSOR_REGISTER; field < CADMUS_FIELD_COUNT; ++field)
    if (strcmp(rest, cadmus_ctl_field_key(field)) == 0) break;
  if (field == CADMUS_FIELD_COUNT) return complain(a, "unknown key '", a->key, "'");
  if (claim(a, &f->axis_origin[axis][field]) != CADMUS_OK) return CADMUS_E_ARG;
  if (f->axis_first[axis].source == 0) {
    f->axis_first[axis].source = a->source;
    f->axis_first[axis].line = a->line;
  }
  return set_axis(a, &f->control.axes[axis], field);
}

/* "axis<N>.<rest>": returns 1 and sets *axis, *rest when key has that shape. */
static int split_axis_key(const char* key, uint32_t* axis, const char** rest, int* digits_ok) {
  const char* p = key + 4;
  char digits[4] = {0};
  size_t n = 0;
  if (strncmp(key, "axis", 4) != 0 || *p < '0' || *p > '9') return 0;
  while (*p >= '0' && *p <= '9') {
    if (n < 3) digits[n] = *p;
    ++n;
    ++p;
  }
  if (*p != '.') return 0;
  *digits_ok = n <= 3 && parse_uint(digits, 0u, 999u, axis);
  *rest = p + 1;
  return 1;
}

static int apply(const assignment* a) {
  uint32_t axis = 0;
  const char* rest = NULL;
  int key, digits_ok = 0;
  if (split_axis_key(a->key, &axis, &rest, &digits_ok)) {
    if (!digits_ok || axis >= CADMUS_CTL_MAX_AXES)
      return complain(a, "'", a->key, "': only axis0 .. axis7 exist");
    return apply_axis_key(a, axis, rest);
  }
  key = parse_word(a->key, global_keys, G_COUNT);
  if (key < 0) return complain(a, "unknown key '", a->key, "'");
  if (claim(a, &a->f->global_origin[key]) != CADMUS_OK) return CADMUS_E_ARG;
  return set_global(a, key);
}

/* ---- lines --------------------------------------------------------------------- */

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/* Trims [*b, *e) of blanks. */
static void trim(const char** b, const char** e) {
  while (*b < *e && is_space(**b)) ++*b;
  while (*e > *b && is_space((*e)[-1])) --*e;
}

static uint8_t source_index(cadmus_ctl_file* f, const char* source) {
  uint8_t i;
  for (i = 0; i < f->n_sources; ++i)
    if (strcmp(f->sources[i], source) == 0) return (uint8_t)(i + 1u);
  if (f->n_sources == CADMUS_CTL_MAX_SOURCES) return 0;
  f->sources[f->n_sources++] = source;
  return f->n_sources;
}

/* One line [b, e) without its newline. */
static int parse_line(assignment* a, const char* b, const char* e) {
  char key[VALUE_MAX + 1], value[VALUE_MAX + 1];
  const char *hash = b, *eq, *kb, *ke, *vb, *ve;
  while (hash < e && *hash != '#') ++hash;
  e = hash;
  trim(&b, &e);
  if (b == e) return CADMUS_OK;
  for (eq = b; eq < e && *eq != '='; ++eq) {
  }
  if (eq == e) return complain(a, "expected key = value", "", "");
  kb = b, ke = eq, vb = eq + 1, ve = e;
  trim(&kb, &ke);
  trim(&vb, &ve);
  if (kb == ke) return complain(a, "expected key = value: the key is missing", "", "");
  if ((size_t)(ke - kb) > VALUE_MAX || (size_t)(ve - vb) > VALUE_MAX)
    return complain(a, "line too long: keys and values have at most 255 characters", "", "");
  memcpy(key, kb, (size_t)(ke - kb));
  key[ke - kb] = '\0';
  memcpy(value, vb, (size_t)(ve - vb));
  value[ve - vb] = '\0';
  a->key = key;
  a->value = value;
  if (vb == ve) return complain(a, "'", key, "' has no value");
  return apply(a);
}

static int start(assignment* a, cadmus_ctl_file* f, const char* source, cadmus_text* t) {
  a->f = f;
  a->message = t;
  a->source = source_index(f, source);
  a->line = 0;
  if (a->source == 0) {
    cadmus_text_str(t, source);
    cadmus_text_str(t, ": too many configuration sources");
    return CADMUS_E_ARG;
  }
  return CADMUS_OK;
}

int cadmus_ctl_file_parse(cadmus_ctl_file* f, const char* source, const char* text, size_t len,
                          char* message, size_t cap) {
  const char* end = text + len;
  cadmus_text t;
  assignment a;
  cadmus_text_start(&t, message, cap);
  if (start(&a, f, source, &t) != CADMUS_OK) return CADMUS_E_ARG;
  while (text < end) {
    const char* eol = text;
    int rc;
    while (eol < end && *eol != '\n') ++eol;
    ++a.line;
    rc = parse_line(&a, text, eol);
    if (rc != CADMUS_OK) return rc;
    text = eol < end ? eol + 1 : end;
  }
  return CADMUS_OK;
}

int cadmus_ctl_file_set(cadmus_ctl_file* f, const char* source, uint32_t line,
                        const char* assignment_text, char* message, size_t cap) {
  cadmus_text t;
  assignment a;
  cadmus_text_start(&t, message, cap);
  if (start(&a, f, source, &t) != CADMUS_OK) return CADMUS_E_ARG;
  a.line = line;
  return parse_line(&a, assignment_text, assignment_text + strlen(assignment_text));
}

/* ---- finish -------------------------------------------------------------------- */

static int count_axes(cadmus_ctl_file* f, cadmus_text* t) {
  int n = 0, i;
  for (i = 0; i < CADMUS_CTL_MAX_AXES; ++i)
    if (f->axis_first[i].source != 0) n = i + 1;
  for (i = 0; i < n; ++i) {
    if (f->axis_first[i].source == 0) {
      int next = i + 1;
      while (f->axis_first[next].source == 0) ++next;
      where(t, f, f->axis_first[next]);
      cadmus_text_str(t, "axis");
      cadmus_text_uint(t, (uint32_t)next);
      cadmus_text_str(t, " is configured but axis");
      cadmus_text_uint(t, (uint32_t)i);
      cadmus_text_str(t, " is not (axes are numbered from 0 without gaps)");
      return CADMUS_E_ARG;
    }
  }
  f->control.n_axes = (uint8_t)n;
  return CADMUS_OK;
}

static int missing(cadmus_text* t, const cadmus_ctl_file* f, int key, const char* text) {
  where(t, f, f->global_origin[G_TRANSPORT]);
  cadmus_text_str(t, global_keys[key]);
  cadmus_text_str(t, text);
  return CADMUS_E_ARG;
}

static int check_link(const cadmus_ctl_file* f, cadmus_text* t) {
  if (f->link.transport == CADMUS_TRANSPORT_SERIAL && f->link.device[0] == '\0')
    return missing(t, f, G_DEVICE, " is not set (the serial device or pty path)");
  if (f->link.transport == CADMUS_TRANSPORT_UDP && f->link.port == 0)
    return missing(t, f, G_PORT, " is not set (the simulator's UDP port)");
  return CADMUS_OK;
}

static void report(const cadmus_ctl_file* f, const cadmus_ctl_problem* p, cadmus_text* t) {
  cadmus_key_origin at = f->global_origin[G_PERIOD];
  if (p->axis >= 0) {
    at = f->axis_origin[p->axis][p->field];
    if (at.source == 0) at = f->axis_first[p->axis];
  }
  where(t, f, at);
  if (p->axis >= 0) {
    cadmus_text_str(t, "axis");
    cadmus_text_uint(t, (uint32_t)p->axis);
    cadmus_text_str(t, ".");
  }
  cadmus_text_str(t, cadmus_ctl_field_key(p->field));
  cadmus_text_str(t, " ");
  cadmus_text_str(t, p->text);
}

int cadmus_ctl_file_finish(cadmus_ctl_file* f, char* message, size_t cap) {
  cadmus_ctl_problem problem;
  cadmus_text t;
  cadmus_text_start(&t, message, cap);
  if (count_axes(f, &t) != CADMUS_OK) return CADMUS_E_ARG;
  if (f->control.n_axes == 0) {
    where(&t, f, f->global_origin[G_PERIOD]);
    cadmus_text_str(&t, "no axis is configured (axis0.sensor.register and so on)");
    return CADMUS_E_ARG;
  }
  if (check_link(f, &t) != CADMUS_OK) return CADMUS_E_ARG;
  if (cadmus_ctl_validate(&f->control, &problem) != CADMUS_OK) {
    report(f, &problem, &t);
    return CADMUS_E_ARG;
  }
  return CADMUS_OK;
}
