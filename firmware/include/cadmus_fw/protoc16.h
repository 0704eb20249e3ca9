/* Protoc16 client: read and write one 16-bit register over a serial line.
 * The thesis's listing B.8 byte for byte (thesis section 4.3.5, docs/protocols.md "Protoc16"). */
#ifndef CADMUS_FW_PROTOC16_H
#define CADMUS_FW_PROTOC16_H

#include <stdint.h>

#include "cadmus_fw/common.h"
#include "cadmus_fw/hal.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct cadmus_p16 {
  cadmus_serial_hal hal;
  uint32_t reply_timeout_ms; /* the longest wait for each of a read's two reply bytes */
} cadmus_p16;

/* Sends 'a' + reg and receives the value, high byte first. Returns CADMUS_OK,
 * CADMUS_E_ARG (reg > 25; nothing is sent), CADMUS_E_TIMEOUT or CADMUS_E_IO.
 * Protocol code only: no floating point, no allocation. */
int cadmus_p16_read(const cadmus_p16* link, uint8_t reg, uint16_t* value);

/* Sends 'A' + reg, the value's high byte, then its low byte. Nothing comes back.
 * Returns CADMUS_OK, CADMUS_E_ARG (reg > 25; nothing is sent) or CADMUS_E_IO. */
int cadmus_p16_write(const cadmus_p16* link, uint8_t reg, uint16_t value);

#ifdef __cplusplus
}
#endif

#endif
