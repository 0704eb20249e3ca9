/* The UDP HAL on Linux: a datagram socket connected to the simulator's host and port,
 * for the UDP exchange client (docs/firmware.md "HAL"; docs/protocols.md "UDP framing"). */
#ifndef CADMUS_FW_LINUX_UDP_H
#define CADMUS_FW_LINUX_UDP_H

#include <stdint.h>

#include "cadmus_fw/hal.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct cadmus_linux_udp {
  int fd;             /* -1 when closed */
  int64_t timeout_ms; /* the socket's receive timeout as last set; -1: not yet */
} cadmus_linux_udp;

/* Resolves host (a name or an IPv4 address) and connects a UDP socket to host:port, so
 * that only the simulator's datagrams are received. Returns 0, or -1 with errno set
 * (EHOSTUNREACH when host does not resolve). */
int cadmus_linux_udp_open(cadmus_linux_udp* sock, const char* host, uint16_t port);

void cadmus_linux_udp_close(cadmus_linux_udp* sock);

/* The HAL for cadmus_udp_client. recv waits out the whole timeout even when ICMP says
 * the port is closed (the simulator may not be up yet, or has just gone away). */
cadmus_udp_hal cadmus_linux_udp_hal(cadmus_linux_udp* sock);

#ifdef __cplusplus
}
#endif

#endif
