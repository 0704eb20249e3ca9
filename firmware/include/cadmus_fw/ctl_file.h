/* The reference controller's configuration: key = value lines from a file or the command
 * line, checked with messages that name the source and line (docs/firmware.md "Config"). */
#ifndef CADMUS_FW_CTL_FILE_H
#define CADMUS_FW_CTL_FILE_H

#include <stddef.h>
#include <stdint.h>

#include "cadmus_fw/controller.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum cadmus_transport {
  CADMUS_TRANSPORT_SERIAL = 0,
  CADMUS_TRANSPORT_UDP = 1
} cadmus_transport;

/* How to reach the simulator and when to stop: the program's part of the file. */
typedef struct cadmus_link_config {
  cadmus_transport transport;
  char device[256];        /* serial: the device or pty path */
  uint32_t baud;           /* serial: bits per second, default 115200 */
  char parity;             /* serial: 'n' (default), 'e' or 'o' */
  uint8_t stop_bits;       /* serial: 1 (default) or 2 */
  char host[128];          /* UDP: the simulator's address, default 127.0.0.1 */
  uint16_t port;           /* UDP: the simulator's port; 0 = not set */
  uint32_t timeout_ms;     /* serial: per reply byte; UDP: per attempt; 0 = 2000 / 500 */
  uint8_t retries;         /* UDP: resends after a timeout, default 3 */
  uint32_t first_sequence; /* UDP: the first request's sequence number, default 1 */
  uint32_t cycles;         /* stop after this many cycles; 0 = until the simulator stops */
  char log[256];           /* a CSV file of every cycle's values; empty = none */
} cadmus_link_config;

#define CADMUS_CTL_MAX_SOURCES 4
#define CADMUS_CTL_GLOBAL_KEYS 16

/* Where a key was set: sources[source - 1], line; source 0 = never set. */
typedef struct cadmus_key_origin {
  uint8_t source;
  uint32_t line;
} cadmus_key_origin;

typedef struct cadmus_ctl_file {
  cadmus_ctl_config control;
  cadmus_link_config link;
  const char* sources[CADMUS_CTL_MAX_SOURCES]; /* names as given: kept, not copied */
  uint8_t n_sources;
  cadmus_key_origin global_origin[CADMUS_CTL_GLOBAL_KEYS];
  cadmus_key_origin axis_origin[CADMUS_CTL_MAX_AXES][CADMUS_FIELD_COUNT];
  cadmus_key_origin axis_first[CADMUS_CTL_MAX_AXES]; /* the first line naming the axis */
} cadmus_ctl_file;

/* Fills f with the defaults of cadmus_ctl_config_defaults and cadmus_link_config. */
void cadmus_ctl_file_init(cadmus_ctl_file* f);

/* Parses len bytes of text from the source named source (a file name; the string must
 * outlive f). Lines are "key = value"; '#' starts a comment; blank lines are skipped. A
 * key given twice in one source is an error; a later source overrides an earlier one.
 * On CADMUS_E_ARG message holds "source:line: problem". */
int cadmus_ctl_file_parse(cadmus_ctl_file* f, const char* source, const char* text, size_t len,
                          char* message, size_t cap);

/* One "key=value" assignment, as from the command line, numbered line within source. */
int cadmus_ctl_file_set(cadmus_ctl_file* f, const char* source, uint32_t line,
                        const char* assignment, char* message, size_t cap);

/* After the last source: counts the axes (axis0 .. axisN-1 must all appear), checks the
 * transport's keys and validates the control law; messages name where the offending
 * key was set. */
int cadmus_ctl_file_finish(cadmus_ctl_file* f, char* message, size_t cap);

#ifdef __cplusplus
}
#endif

#endif
