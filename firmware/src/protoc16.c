/* Protoc16 client (see cadmus_fw/protoc16.h): one command byte, then the value's
 * two bytes, high first, in the direction the operation needs. */
#include "cadmus_fw/protoc16.h"

/* Any HAL error other than a timeout is reported as a transport error. */
static int transport_status(int rc) {
  return rc == CADMUS_E_TIMEOUT ? CADMUS_E_TIMEOUT : CADMUS_E_IO;
}

static int send_byte(const cadmus_p16* link, uint8_t byte) {
  return (*link->hal.putc)(link->hal.ctx, byte) < 0 ? CADMUS_E_IO : CADMUS_OK;
}

static int receive_byte(const cadmus_p16* link, uint8_t* byte) {
  int rc = (*link->hal.getc)(link->hal.ctx, byte, link->reply_timeout_ms);
  return rc < 0 ? transport_status(rc) : CADMUS_OK;
}

int cadmus_p16_read(const cadmus_p16* link, uint8_t reg, uint16_t* value) {
  uint8_t high = 0, low = 0;
  int rc;
  if (reg >= CADMUS_REGISTER_COUNT) return CADMUS_E_ARG;
  rc = send_byte(link, (uint8_t)('a' + reg));
  if (rc == CADMUS_OK) rc = receive_byte(link, &high);
  if (rc == CADMUS_OK) rc = receive_byte(link, &low);
  if (rc == CADMUS_OK) *value = (uint16_t)((unsigned)high << 8 | low);
  return rc;
}

int cadmus_p16_write(const cadmus_p16* link, uint8_t reg, uint16_t value) {
  int rc;
  if (reg >= CADMUS_REGISTER_COUNT) return CADMUS_E_ARG;
  if (link->hal.write) {
    const uint8_t command[3] = {(uint8_t)('A' + reg), (uint8_t)(value >> 8), (uint8_t)(value & 0xFFu)};
    return (*link->hal.write)(link->hal.ctx, command, sizeof command) < 0 ? CADMUS_E_IO : CADMUS_OK;
  }
  rc = send_byte(link, (uint8_t)('A' + reg));
  if (rc == CADMUS_OK) rc = send_byte(link, (uint8_t)(value >> 8));
  if (rc == CADMUS_OK) rc = send_byte(link, (uint8_t)(value & 0xFFu));
  return rc;
}
