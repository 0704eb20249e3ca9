/* Serial HAL on Linux (see cadmus_fw/linux_serial.h): termios raw mode, poll for the
 * read timeout, one write per byte. */
#define _DEFAULT_SOURCE /* the higher Bxxxx baud constants and CRTSCTS */

#include "cadmus_fw/linux_serial.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include "cadmus_fw/common.h"

static int speed_of(uint32_t baud, speed_t* speed) {
  static const struct {
    uint32_t baud;
    speed_t speed;
  } table[] = {{50, B50},           {75, B75},           {110, B110},         {134, B134},
               {150, B150},         {200, B200},         {300, B300},         {600, B600},
               {1200, B1200},       {1800, B1800},       {2400, B2400},       {4800, B4800},
               {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
               {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
               {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
               {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000}, {3000000, B3000000},
               {3500000, B3500000}, {4000000, B4000000}};
  unsigned i;
  for (i = 0; i < sizeof table / sizeof table[0]; ++i) {
    if (table[i].baud == baud) {
      *speed = table[i].speed;
      return 0;
    }
  }
  return -1;
}

/* 8 data bits, the given parity and stop bits, no flow control, no processing. */
static int configure(int fd, speed_t speed, char parity, uint8_t stop_bits) {
  struct termios tio;
  if (tcgetattr(fd, &tio) != 0) return -1;
  tio.c_iflag &=
      ~(tcflag_t)(IGNBRK | BRKINT | PARMRK | ISTRIP | INLCR | IGNCR | ICRNL | IXON | IXOFF | INPCK);
  tio.c_oflag &= ~(tcflag_t)OPOST;
  tio.c_lflag &= ~(tcflag_t)(ECHO | ECHONL | ICANON | ISIG | IEXTEN);
  tio.c_cflag &= ~(tcflag_t)(CSIZE | PARENB | PARODD | CSTOPB | CRTSCTS);
  tio.c_cflag |= CS8 | CREAD | CLOCAL;
  if (parity == 'e' || parity == 'o') tio.c_cflag |= PARENB;
  if (parity == 'o') tio.c_cflag |= PARODD;
  if (stop_bits == 2) tio.c_cflag |= CSTOPB;
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (cfsetispeed(&tio, speed) != 0 || cfsetospeed(&tio, speed) != 0) return -1;
  if (tcsetattr(fd, TCSANOW, &tio) != 0) return -1;
  return tcflush(fd, TCIOFLUSH);
}

int cadmus_linux_serial_open(cadmus_linux_serial* port, const char* path, uint32_t baud,
                             char parity, uint8_t stop_bits) {
  speed_t speed;
  int fd, flags, saved;
  port->fd = -1;
  if (speed_of(baud, &speed) != 0 || (parity != 'n' && parity != 'e' && parity != 'o') ||
      (stop_bits != 1 && stop_bits != 2)) {
    errno = EINVAL;
    return -1;
  }
  /* O_NONBLOCK so that open does not wait for a modem's carrier; cleared below. */
  fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) return -1;
  flags = fcntl(fd, F_GETFL);
  if (flags < 0 || fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0 ||
      configure(fd, speed, parity, stop_bits) != 0) {
    saved = errno;
    close(fd);
    errno = saved;
    return -1;
  }
  port->fd = fd;
  port->rx_begin = port->rx_end = 0;
  return 0;
}

void cadmus_linux_serial_close(cadmus_linux_serial* port) {
  if (port->fd >= 0) close(port->fd);
  port->fd = -1;
}

static int serial_putc(void* ctx, uint8_t byte) {
  const cadmus_linux_serial* port = (const cadmus_linux_serial*)ctx;
  for (;;) {
    ssize_t n = write(port->fd, &byte, 1);
    if (n == 1) return 0;
    if (n < 0 && errno == EINTR) continue;
    return CADMUS_E_IO;
  }
}

/* A whole command in one write(): one system call instead of one per byte. */
static int serial_write(void* ctx, const uint8_t* buf, size_t n) {
  const cadmus_linux_serial* port = (const cadmus_linux_serial*)ctx;
  while (n > 0) {
    ssize_t done = write(port->fd, buf, n);
    if (done < 0 && errno == EINTR) continue;
    if (done <= 0) return CADMUS_E_IO;
    buf += done;
    n -= (size_t)done;
  }
  return 0;
}

/* A byte from what the last read brought, else one wait and one read of all that has
 * arrived: a two-byte answer costs a poll and a read, not a poll and a read per byte.
 * Protoc16 sends nothing unasked, so nothing read ahead belongs to a later request. */
static int serial_getc(void* ctx, uint8_t* byte, uint32_t timeout_ms) {
  cadmus_linux_serial* port = (cadmus_linux_serial*)ctx;
  struct pollfd p;
  int ready;
  ssize_t n;
  if (port->rx_begin == port->rx_end) {
    p.fd = port->fd;
    p.events = POLLIN;
    p.revents = 0;
    do {
      ready = poll(&p, 1, timeout_ms > 2147483647u ? 2147483647 : (int)timeout_ms);
    } while (ready < 0 && errno == EINTR);
    if (ready == 0) return CADMUS_E_TIMEOUT;
    if (ready < 0) return CADMUS_E_IO;
    if ((p.revents & POLLIN) == 0) return CADMUS_E_IO; /* hang-up or error, nothing to read */
    n = read(port->fd, port->rx, sizeof port->rx);
    if (n <= 0) return CADMUS_E_IO;
    port->rx_begin = 0;
    port->rx_end = (uint8_t)n;
  }
  *byte = port->rx[port->rx_begin++];
  return 0;
}

cadmus_serial_hal cadmus_linux_serial_hal(cadmus_linux_serial* port) {
  cadmus_serial_hal hal;
  hal.ctx = port;
  hal.putc = serial_putc;
  hal.getc = serial_getc;
  hal.write = serial_write;
  return hal;
}
