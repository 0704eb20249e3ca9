/* The serial HAL on Linux: a termios device (/dev/ttyUSB0, /dev/ttyACM0) or a pty path,
 * raw 8 data bits, for the Protoc16 client (docs/firmware.md "HAL"; thesis section 4.3.5). */
#ifndef CADMUS_FW_LINUX_SERIAL_H
#define CADMUS_FW_LINUX_SERIAL_H

#include <stdint.h>

#include "cadmus_fw/hal.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct cadmus_linux_serial {
  int fd; /* -1 when closed */
  uint8_t rx[32];          /* bytes read ahead of getc, rx[rx_begin..rx_end) */
  uint8_t rx_begin, rx_end;
} cadmus_linux_serial;

/* Opens path raw (no echo, no line editing, no flow control) at baud with parity 'n',
 * 'e' or 'o' and 1 or 2 stop bits, and drops whatever was pending in either direction.
 * Returns 0, or -1 with errno set (EINVAL for a baud rate termios does not know). */
int cadmus_linux_serial_open(cadmus_linux_serial* port, const char* path, uint32_t baud,
                             char parity, uint8_t stop_bits);

void cadmus_linux_serial_close(cadmus_linux_serial* port);

/* The HAL for cadmus_p16: putc writes one byte; getc polls with the timeout. */
cadmus_serial_hal cadmus_linux_serial_hal(cadmus_linux_serial* port);

#ifdef __cplusplus
}
#endif

#endif
