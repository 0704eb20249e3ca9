/* Status code descriptions (see cadmus_fw/common.h). */
#include "cadmus_fw/common.h"

const char* cadmus_status_text(int status) {
  switch (status) {
    case CADMUS_OK:
      return "ok";
    case CADMUS_E_TIMEOUT:
      return "timed out";
    case CADMUS_E_IO:
      return "transport error";
    case CADMUS_E_ARG:
      return "bad argument";
    case CADMUS_E_MAGIC:
      return "reply without the CD magic";
    case CADMUS_E_VERSION:
      return "reply of another protocol version";
    case CADMUS_E_TYPE:
      return "datagram is not a reply";
    case CADMUS_E_LENGTH:
      return "reply of the wrong length";
    case CADMUS_E_SEQUENCE:
      return "reply to another request";
    case CADMUS_E_MISMATCH:
      return "reply's reads differ from the request's";
    default:
      return "unknown status";
  }
}
