/* UDP HAL on Linux (see cadmus_fw/linux_udp.h): a connected datagram socket; the
 * receive timeout is a deadline on the monotonic clock, waited for by the receive
 * itself (SO_RCVTIMEO) rather than a poll before it. */
#define _DEFAULT_SOURCE /* getaddrinfo, clock_gettime */

#include "cadmus_fw/linux_udp.h"

#include <errno.h>
#include <netdb.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include "cadmus_fw/common.h"

int cadmus_linux_udp_open(cadmus_linux_udp* sock, const char* host, uint16_t port) {
  struct addrinfo hints, *found = NULL;
  char service[6];
  int fd, saved, i = 5;
  unsigned p = port;
  sock->fd = -1;
  service[i] = '\0';
  do {
    service[--i] = (char)('0' + p % 10u);
    p /= 10u;
  } while (p != 0u);
  memset(&hints, 0, sizeof hints);
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  if (getaddrinfo(host, service + i, &hints, &found) != 0 || found == NULL) {
    errno = EHOSTUNREACH;
    return -1;
  }
  fd = socket(found->ai_family, found->ai_socktype, found->ai_protocol);
  if (fd < 0 || connect(fd, found->ai_addr, found->ai_addrlen) != 0) {
    saved = errno;
    if (fd >= 0) close(fd);
    freeaddrinfo(found);
    errno = saved;
    return -1;
  }
  freeaddrinfo(found);
  sock->fd = fd;
  sock->timeout_ms = -1;
  return 0;
}

void cadmus_linux_udp_close(cadmus_linux_udp* sock) {
  if (sock->fd >= 0) close(sock->fd);
  sock->fd = -1;
}

static int udp_send(void* ctx, const uint8_t* buf, size_t n) {
  const cadmus_linux_udp* sock = (const cadmus_linux_udp*)ctx;
  int tries;
  /* A pending ICMP "port unreachable" fails the next send once; the datagram is then
   * not sent, so send again. */
  for (tries = 0; tries < 3; ++tries) {
    ssize_t sent = send(sock->fd, buf, n, 0);
    if (sent == (ssize_t)n) return (int)sent;
    if (sent < 0 && (errno == EINTR || errno == ECONNREFUSED)) continue;
    return CADMUS_E_IO;
  }
  return CADMUS_E_IO;
}

static int64_t now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (int64_t)t.tv_sec * 1000 + t.tv_nsec / 1000000;
}

/* The receive's own timeout, in milliseconds, set only when it changes: a controller
 * waiting the same time every cycle then costs one system call per reply. */
static int set_timeout(cadmus_linux_udp* sock, int64_t ms) {
  struct timeval tv;
  if (ms == sock->timeout_ms) return 0;
  tv.tv_sec = (time_t)(ms / 1000);
  tv.tv_usec = (suseconds_t)(ms % 1000 * 1000);
  if (setsockopt(sock->fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) return -1;
  sock->timeout_ms = ms;
  return 0;
}

static int udp_recv(void* ctx, uint8_t* buf, size_t cap, uint32_t timeout_ms) {
  cadmus_linux_udp* sock = (cadmus_linux_udp*)ctx;
  const int64_t deadline = now_ms() + timeout_ms;
  for (;;) {
    const int64_t left = deadline - now_ms();
    ssize_t n;
    /* Waiting is the receive itself (blocking, with SO_RCVTIMEO); with no time left, a look. */
    if (left > 0 && set_timeout(sock, left) != 0) return CADMUS_E_IO;
    n = recv(sock->fd, buf, cap, left > 0 ? 0 : MSG_DONTWAIT);
    if (n >= 0) return (int)n;
    /* EAGAIN: the timeout passed. ECONNREFUSED: an ICMP error from an earlier send,
     * consumed by this call, so the next one waits. */
    if (errno != EINTR && errno != EAGAIN && errno != EWOULDBLOCK && errno != ECONNREFUSED) return CADMUS_E_IO;
    if (left <= 0) return CADMUS_E_TIMEOUT;
  }
}

cadmus_udp_hal cadmus_linux_udp_hal(cadmus_linux_udp* sock) {
  cadmus_udp_hal hal;
  hal.ctx = sock;
  hal.send = udp_send;
  hal.recv = udp_recv;
  return hal;
}
