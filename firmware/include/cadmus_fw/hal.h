/* The hardware abstraction a board implements: one byte in and out for a serial line,
 * one datagram in and out for UDP. The transports of docs/protocols.md (thesis section 4.3.5). */
#ifndef CADMUS_FW_HAL_H
#define CADMUS_FW_HAL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A serial line (UART, USB CDC, pty). The library calls the members as
 * (*hal->putc)(...), so a platform whose <stdio.h> defines putc or getc as
 * function-like macros does not break it. */
typedef struct cadmus_serial_hal {
  void* ctx; /* passed back unchanged: the UART, the file descriptor, ... */
  /* Sends one byte (8N1 framing is the UART's). Returns 0, or a negative value on error. */
  int (*putc)(void* ctx, uint8_t byte);
  /* Waits at most timeout_ms for one byte. Returns 0 with *byte set, CADMUS_E_TIMEOUT
   * when none arrived, or another negative value on error. */
  int (*getc)(void* ctx, uint8_t* byte, uint32_t timeout_ms);
  /* Optional (NULL: the library sends byte by byte through putc). Sends n bytes, a
   * whole command, at once; returns 0, or a negative value on error. The bytes on the
   * line are the same; a UART with a FIFO or DMA, or an OS, saves per-byte costs. */
  int (*write)(void* ctx, const uint8_t* buf, size_t n);
} cadmus_serial_hal;

/* A UDP socket already addressed to the simulator (host and port are the HAL's). */
typedef struct cadmus_udp_hal {
  void* ctx;
  /* Sends one datagram of n bytes. Returns a value >= 0, or a negative value on error. */
  int (*send)(void* ctx, const uint8_t* buf, size_t n);
  /* Waits at most timeout_ms for one datagram from the simulator and copies at most
   * cap bytes of it into buf (a longer datagram is cut to cap). Returns the number
   * of bytes copied, CADMUS_E_TIMEOUT when none arrived, or another negative value. */
  int (*recv)(void* ctx, uint8_t* buf, size_t cap, uint32_t timeout_ms);
} cadmus_udp_hal;

#ifdef __cplusplus
}
#endif

#endif
