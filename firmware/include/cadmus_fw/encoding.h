/* Register value encodings: engineering value <-> raw 16-bit register contents.
 * Implements the encodings table of docs/protocols.md (listing B.11's torques). */
#ifndef CADMUS_FW_ENCODING_H
#define CADMUS_FW_ENCODING_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum cadmus_encoding {
  CADMUS_ENCODING_UNSIGNED = 0, /* value = (raw - offset) x scale */
  CADMUS_ENCODING_SIGNED = 1,   /* value = int16(raw) x scale */
  CADMUS_ENCODING_COUNTER = 2,  /* raw wraps modulo 2^16; take differences */
  CADMUS_ENCODING_FLOAT32 = 3   /* IEEE 754 single: high half in reg n, low half in n + 1 */
} cadmus_encoding;

/* (raw - offset) x scale; the thesis's torque is offset 512, scale 0.0625 N m. */
double cadmus_decode_unsigned(uint16_t raw, int32_t offset, double scale);

/* The raw value nearest to value / scale + offset (a raw value halfway rounds up),
 * saturated to 0 .. 65535. *saturated (if not NULL) becomes 1 when the value was out of
 * range, NaN, or scale was 0, else 0; NaN and scale 0 give the raw of value 0. */
uint16_t cadmus_encode_unsigned(double value, int32_t offset, double scale, int* saturated);

/* int16(raw) x scale, two's complement. */
double cadmus_decode_signed(uint16_t raw, double scale);

/* The two's complement of the integer nearest to value / scale, saturated to
 * -32768 .. 32767; *saturated as for cadmus_encode_unsigned. */
uint16_t cadmus_encode_signed(double value, double scale, int* saturated);

/* now - before modulo 2^16, as the signed difference in -32768 .. 32767: correct
 * across the wrap as long as fewer than 32768 counts pass between two readings. */
int32_t cadmus_counter_difference(uint16_t now, uint16_t before);

/* The IEEE 754 single whose bits are high << 16 | low. */
float cadmus_decode_float32(uint16_t high, uint16_t low);

/* Splits value's bits: *high for register n, *low for register n + 1. */
void cadmus_encode_float32(float value, uint16_t* high, uint16_t* low);

#ifdef __cplusplus
}
#endif

#endif
