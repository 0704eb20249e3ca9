/* Status codes and register limits shared by the controller-side library and its HAL.
 * Implements the register space of docs/protocols.md (thesis 4.3.5): 26 registers, 0..25. */
#ifndef CADMUS_FW_COMMON_H
#define CADMUS_FW_COMMON_H

#ifdef __cplusplus
extern "C" {
#endif

/* Registers are numbered 0 .. CADMUS_REGISTER_COUNT - 1 ('a'..'z' in Protoc16). */
#define CADMUS_REGISTER_COUNT 26

/* Every library function returns CADMUS_OK or one of these negative codes. A HAL
 * function returns 0, CADMUS_E_TIMEOUT when nothing arrived in time, or any other
 * negative value for a transport error (the library reports that as CADMUS_E_IO). */
enum {
  CADMUS_OK = 0,
  CADMUS_E_TIMEOUT = -1,  /* nothing arrived within the timeout (after every retry) */
  CADMUS_E_IO = -2,       /* the HAL reported a transport error */
  CADMUS_E_ARG = -3,      /* a bad argument: register id, count, buffer size, parameter */
  CADMUS_E_MAGIC = -4,    /* a reply without the "CD" magic */
  CADMUS_E_VERSION = -5,  /* a reply of another protocol version */
  CADMUS_E_TYPE = -6,     /* a datagram that is not a reply */
  CADMUS_E_LENGTH = -7,   /* a reply shorter than 15 bytes or not 15 + 3 R long */
  CADMUS_E_SEQUENCE = -8, /* a reply to another request (a late or foreign reply) */
  CADMUS_E_MISMATCH = -9  /* a reply whose reads are not the request's reads */
};

/* A short English description of a status code, for messages. */
const char* cadmus_status_text(int status);

#ifdef __cplusplus
}
#endif

#endif
