/* A PC stand-in for a user's controller board: PID per axis over Protoc16 (serial or pty)
 * or the UDP framing, in lockstep with Cadmus (docs/firmware.md; thesis 4.3.3, 4.3.5). */
#define _DEFAULT_SOURCE

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cadmus_fw/ctl_file.h"
#include "cadmus_fw/ctl_run.h"
#include "cadmus_fw/linux_serial.h"
#include "cadmus_fw/linux_udp.h"

enum { EXIT_CONFIG = 2, EXIT_LINK = 3 };
#define CONFIG_MAX (1u << 20)
#define COMMAND_LINE "command line"

static const char usage[] =
    "usage: cadmus_reference_controller [-c FILE] [--serial DEVICE | --udp [HOST:]PORT]\n"
    "                                   [key=value ...]\n"
    "  -c, --config FILE     read key = value lines from FILE (docs/firmware.md)\n"
    "  --serial DEVICE       transport=serial device=DEVICE\n"
    "  --udp [HOST:]PORT     transport=udp host=HOST port=PORT (host 127.0.0.1 if omitted)\n"
    "  key=value             set one key; options and keys override the file\n"
    "  -h, --help            show this text\n"
    "example: cadmus_reference_controller -c antenna.conf --serial /dev/ttyUSB0 cycles=1000\n";

/* Reads a whole file into a heap buffer (the program may allocate; the library does not). */
static char* read_file(const char* path, size_t* len) {
  FILE* in = fopen(path, "rb");
  char* text;
  if (in == NULL) return NULL;
  text = malloc(CONFIG_MAX + 1u);
  if (text != NULL) {
    *len = fread(text, 1, CONFIG_MAX + 1u, in);
    if (ferror(in) || *len > CONFIG_MAX) {
      if (!ferror(in)) errno = EFBIG;
      free(text);
      text = NULL;
    }
  }
  fclose(in);
  return text;
}

static int load_file(cadmus_ctl_file* f, const char* path) {
  char message[512];
  size_t len = 0;
  char* text = read_file(path, &len);
  int rc;
  if (text == NULL) {
    fprintf(stderr, "cannot read config file '%s': %s\n", path, strerror(errno));
    return -1;
  }
  rc = cadmus_ctl_file_parse(f, path, text, len, message, sizeof message);
  free(text);
  if (rc != CADMUS_OK) fprintf(stderr, "%s\n", message);
  return rc == CADMUS_OK ? 0 : -1;
}

static int is_option(const char* arg, const char* short_name, const char* long_name) {
  return (short_name != NULL && strcmp(arg, short_name) == 0) || strcmp(arg, long_name) == 0;
}

/* Applies one assignment from argument number line; prints the message on error. */
static int assign(cadmus_ctl_file* f, uint32_t line, const char* key, const char* value) {
  char text[600], message[512];
  int n = snprintf(text, sizeof text, "%s=%s", key, value);
  if (n < 0 || (size_t)n >= sizeof text) {
    fprintf(stderr, "%s:%lu: argument too long\n", COMMAND_LINE, (unsigned long)line);
    return -1;
  }
  if (cadmus_ctl_file_set(f, COMMAND_LINE, line, text, message, sizeof message) != CADMUS_OK) {
    fprintf(stderr, "%s\n", message);
    return -1;
  }
  return 0;
}

/* --udp [HOST:]PORT as the three keys it stands for. */
static int assign_udp(cadmus_ctl_file* f, uint32_t line, const char* where) {
  char host[256];
  const char* colon = strrchr(where, ':');
  const char* port = colon != NULL ? colon + 1 : where;
  size_t n = colon != NULL ? (size_t)(colon - where) : 0u;
  if (n >= sizeof host) n = sizeof host - 1u;
  memcpy(host, where, n);
  host[n] = '\0';
  if (assign(f, line, "transport", "udp") != 0) return -1;
  if (n > 0 && assign(f, line, "host", host) != 0) return -1;
  return assign(f, line, "port", port);
}

/* Options that take a value; returns 1 and sets *value when argv[*i] is one. */
static int option_value(int argc, char** argv, int* i, const char** value) {
  if (!is_option(argv[*i], "-c", "--config") && !is_option(argv[*i], NULL, "--serial") &&
      !is_option(argv[*i], NULL, "--udp"))
    return 0;
  if (*i + 1 >= argc) {
    fprintf(stderr, "%s needs a value\n%s", argv[*i], usage);
    exit(EXIT_CONFIG);
  }
  *value = argv[++*i];
  return 1;
}

/* First pass: the config file. Second pass: options and key=value, which override it;
 * each is numbered by its position on the command line for messages. */
static int configure(cadmus_ctl_file* f, int argc, char** argv) {
  char message[512];
  const char* value = NULL;
  int i;
  for (i = 1; i < argc; ++i) {
    if (is_option(argv[i], "-h", "--help")) {
      fputs(usage, stdout);
      exit(0);
    }
    if (option_value(argc, argv, &i, &value)) {
      if (is_option(argv[i - 1], "-c", "--config") && load_file(f, value) != 0) return -1;
    } else if (strchr(argv[i], '=') == NULL) {
      fprintf(stderr, "unknown argument '%s'\n%s", argv[i], usage);
      return -1;
    }
  }
  for (i = 1; i < argc; ++i) {
    const uint32_t line = (uint32_t)i;
    int rc = 0;
    if (option_value(argc, argv, &i, &value)) {
      if (is_option(argv[i - 1], NULL, "--serial"))
        rc = assign(f, line, "transport", "serial") != 0 || assign(f, line, "device", value) != 0;
      else if (is_option(argv[i - 1], NULL, "--udp"))
        rc = assign_udp(f, line, value);
    } else if (cadmus_ctl_file_set(f, COMMAND_LINE, line, argv[i], message, sizeof message) !=
               CADMUS_OK) {
      fprintf(stderr, "%s\n", message);
      rc = -1;
    }
    if (rc != 0) return -1;
  }
  if (cadmus_ctl_file_finish(f, message, sizeof message) != CADMUS_OK) {
    fprintf(stderr, "%s\n", message);
    return -1;
  }
  return 0;
}

/* ---- the per-cycle log --------------------------------------------------------- */

static void log_header(FILE* log, const cadmus_ctl* ctl) {
  unsigned i;
  fputs("cycle", log);
  for (i = 0; i < ctl->config.n_axes; ++i)
    fprintf(log, ",axis%u.reference,axis%u.measurement,axis%u.command", i, i, i);
  fputc('\n', log);
}

static void log_cycle(void* ctx, const cadmus_ctl* ctl, uint32_t k) {
  FILE* log = (FILE*)ctx;
  unsigned i;
  fprintf(log, "%lu", (unsigned long)k);
  for (i = 0; i < ctl->config.n_axes; ++i)
    fprintf(log, ",%.17g,%.17g,%.17g", ctl->last[i].reference, ctl->last[i].measurement,
            ctl->last[i].command);
  fputc('\n', log);
}

/* ---- the run ------------------------------------------------------------------- */

static const char* stop_text(cadmus_ctl_stop stop) {
  switch (stop) {
    case CADMUS_STOP_CYCLE_LIMIT:
      return "cycle limit";
    case CADMUS_STOP_NO_ANSWER:
      return "no answer";
    case CADMUS_STOP_LINK_ERROR:
      return "link error";
    default:
      return "finished";
  }
}

static int run_serial(const cadmus_link_config* link, cadmus_ctl* ctl, FILE* log,
                      cadmus_ctl_run_result* result) {
  cadmus_linux_serial port;
  cadmus_p16 p16;
  if (cadmus_linux_serial_open(&port, link->device, link->baud, link->parity, link->stop_bits) !=
      0) {
    fprintf(stderr, "cannot open serial device '%s' at %lu baud: %s%s\n", link->device,
            (unsigned long)link->baud, strerror(errno),
            errno == EACCES ? " (is this user in the dialout group?)" : "");
    return -1;
  }
  p16.hal = cadmus_linux_serial_hal(&port);
  p16.reply_timeout_ms = link->timeout_ms != 0u ? link->timeout_ms : 2000u;
  cadmus_ctl_run_serial(ctl, &p16, link->cycles, log != NULL ? log_cycle : NULL, log, result);
  cadmus_linux_serial_close(&port);
  if (!result->started)
    fprintf(stderr, "no answer from '%s' within %lu ms: is the simulator running on it?\n",
            link->device, (unsigned long)p16.reply_timeout_ms);
  return 0;
}

static int run_udp(const cadmus_link_config* link, cadmus_ctl* ctl, FILE* log,
                   cadmus_ctl_run_result* result, uint32_t* resends, uint32_t* discarded) {
  cadmus_linux_udp sock;
  cadmus_udp_client client;
  if (cadmus_linux_udp_open(&sock, link->host, link->port) != 0) {
    fprintf(stderr, "cannot reach %s:%u over UDP: %s\n", link->host, (unsigned)link->port,
            strerror(errno));
    return -1;
  }
  cadmus_udp_client_init(&client, cadmus_linux_udp_hal(&sock),
                         link->timeout_ms != 0u ? link->timeout_ms : 500u, link->retries,
                         link->first_sequence);
  cadmus_ctl_run_udp(ctl, &client, link->cycles, log != NULL ? log_cycle : NULL, log, result);
  cadmus_linux_udp_close(&sock);
  *resends = client.resends;
  *discarded = client.discarded;
  if (!result->started)
    fprintf(stderr, "no reply from %s:%u after %u attempts: is the simulator running?\n",
            link->host, (unsigned)link->port, (unsigned)link->retries + 1u);
  if (result->step_mismatches > 0)
    fprintf(stderr,
            "warning: %lu replies did not advance the step index by one: does the "
            "scenario expect command registers this controller does not write?\n",
            (unsigned long)result->step_mismatches);
  if (result->refused > 0)
    fprintf(stderr,
            "warning: the simulator refused %lu writes or reads: check the registers "
            "against the scenario's register map\n",
            (unsigned long)result->refused);
  return 0;
}

int main(int argc, char** argv) {
  static cadmus_ctl_file file; /* large: kept off the stack */
  static cadmus_ctl ctl;
  cadmus_ctl_run_result result;
  char message[256];
  FILE* log = NULL;
  uint32_t resends = 0, discarded = 0;
  int rc, udp;
  cadmus_ctl_file_init(&file);
  if (configure(&file, argc, argv) != 0) return EXIT_CONFIG;
  udp = file.link.transport == CADMUS_TRANSPORT_UDP;
  if (cadmus_ctl_init(&ctl, &file.control, message, sizeof message) != CADMUS_OK) {
    fprintf(stderr, "%s\n", message);
    return EXIT_CONFIG;
  }
  if (file.link.log[0] != '\0') {
    log = fopen(file.link.log, "w");
    if (log == NULL) {
      fprintf(stderr, "cannot write log file '%s': %s\n", file.link.log, strerror(errno));
      return EXIT_CONFIG;
    }
    log_header(log, &ctl);
  }
  if (udp)
    rc = run_udp(&file.link, &ctl, log, &result, &resends, &discarded);
  else
    rc = run_serial(&file.link, &ctl, log, &result);
  if (log != NULL) fclose(log);
  if (rc != 0) return EXIT_LINK;
  printf("cycles: %lu\nstop: %s\nsaturated: %lu\n", (unsigned long)result.cycles,
         stop_text(result.stop), (unsigned long)ctl.saturated);
  if (udp)
    printf("resends: %lu\ndiscarded: %lu\nstep_mismatches: %lu\nrefused: %lu\nstalled: %lu\n",
           (unsigned long)resends, (unsigned long)discarded, (unsigned long)result.step_mismatches,
           (unsigned long)result.refused, (unsigned long)result.stalled);
  return result.started ? 0 : EXIT_LINK;
}
