/* Register value encodings (see cadmus_fw/encoding.h). Rounding and saturation are done
 * in double before any conversion to an integer, which would be undefined out of range. */
#include "cadmus_fw/encoding.h"

#include <float.h>
#include <string.h>

/* The bit copy below needs float to be IEEE 754 binary32. */
typedef char
    cadmus_float_is_binary32[(sizeof(float) == 4 && FLT_MANT_DIG == 24 && FLT_MAX_EXP == 128) ? 1
                                                                                              : -1];

/* The integer nearest to x (halves away from zero) if it lies in lo .. hi; otherwise the
 * nearer end, with *saturated set. A NaN gives fallback. */
static int32_t round_into(double x, int32_t lo, int32_t hi, int32_t fallback, int* saturated) {
  int sat = 0;
  int32_t r;
  if (x != x) {
    sat = 1;
    r = fallback;
  } else if (x >= (double)hi + 0.5) {
    sat = 1;
    r = hi;
  } else if (x <= (double)lo - 0.5) {
    sat = 1;
    r = lo;
  } else {
    r = x >= 0.0 ? (int32_t)(x + 0.5) : -(int32_t)(-x + 0.5);
  }
  if (saturated != NULL) *saturated = sat;
  return r;
}

static int32_t clamp_raw(int32_t raw, int32_t lo, int32_t hi) {
  return raw < lo ? lo : raw > hi ? hi : raw;
}

double cadmus_decode_unsigned(uint16_t raw, int32_t offset, double scale) {
  return ((double)raw - (double)offset) * scale;
}

uint16_t cadmus_encode_unsigned(double value, int32_t offset, double scale, int* saturated) {
  int32_t zero = clamp_raw(offset, 0, 65535);
  if (scale == 0.0) {
    if (saturated != NULL) *saturated = 1;
    return (uint16_t)zero;
  }
  return (uint16_t)round_into(value / scale + (double)offset, 0, 65535, zero, saturated);
}

static int32_t to_int16(uint16_t raw) {
  return raw >= 32768u ? (int32_t)raw - 65536 : (int32_t)raw;
}

double cadmus_decode_signed(uint16_t raw, double scale) { return (double)to_int16(raw) * scale; }

uint16_t cadmus_encode_signed(double value, double scale, int* saturated) {
  int32_t r;
  if (scale == 0.0) {
    if (saturated != NULL) *saturated = 1;
    return 0;
  }
  r = round_into(value / scale, -32768, 32767, 0, saturated);
  return (uint16_t)(r < 0 ? r + 65536 : r);
}

int32_t cadmus_counter_difference(uint16_t now, uint16_t before) {
  return to_int16((uint16_t)(now - before));
}

float cadmus_decode_float32(uint16_t high, uint16_t low) {
  uint32_t bits = (uint32_t)high << 16 | low;
  float value;
  memcpy(&value, &bits, sizeof value);
  return value;
}

void cadmus_encode_float32(float value, uint16_t* high, uint16_t* low) {
  uint32_t bits;
  memcpy(&bits, &value, sizeof bits);
  *high = (uint16_t)(bits >> 16);
  *low = (uint16_t)(bits & 0xFFFFu);
}
