/* A Modbus master shaped like a PLC's cyclic task, on libmodbus (docs/wiring.md "A PLC over
 * Modbus"): each scan reads the input image (input registers), runs the program (the
 * reference controller's law from a .conf, cadmus_ctl_cycle) and writes the output image
 * (holding registers, one FC16 per command register). Against a lockstep scenario the
 * output write steps the plant once per scan; against a realtime one, --scan-ms paces the
 * scans on CLOCK_MONOTONIC as a PLC's task period does.
 *
 *   cadmus_modbus_plc_master -c spindle_pid.conf --tcp 127.0.0.1:1502
 *   cadmus_modbus_plc_master -c spindle_pid.conf --rtu /dev/ttyUSB0 --baud 19200 --unit 1
 *
 * Ends with status 0 when a write is answered with exception 04 (the run is over). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <modbus/modbus.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cadmus_fw/controller.h"
#include "cadmus_fw/ctl_file.h"

#define CONFIG_MAX 65536u

static const char usage[] =
    "usage: cadmus_modbus_plc_master -c FILE (--tcp HOST:PORT | --rtu DEVICE) [--baud N]\n"
    "                                [--unit N] [--scan-ms N]\n";

typedef struct options {
  const char* config;
  const char* tcp;
  const char* rtu;
  int baud, unit, scan_ms;
} options;

static int parse_options(int argc, char** argv, options* o) {
  int i;
  o->config = o->tcp = o->rtu = NULL;
  o->baud = 115200;
  o->unit = 1;
  o->scan_ms = 0;
  for (i = 1; i + 1 < argc; i += 2) {
    if (strcmp(argv[i], "-c") == 0) o->config = argv[i + 1];
    else if (strcmp(argv[i], "--tcp") == 0) o->tcp = argv[i + 1];
    else if (strcmp(argv[i], "--rtu") == 0) o->rtu = argv[i + 1];
    else if (strcmp(argv[i], "--baud") == 0) o->baud = atoi(argv[i + 1]);
    else if (strcmp(argv[i], "--unit") == 0) o->unit = atoi(argv[i + 1]);
    else if (strcmp(argv[i], "--scan-ms") == 0) o->scan_ms = atoi(argv[i + 1]);
    else return -1;
  }
  return i == argc && o->config != NULL && (o->tcp == NULL) != (o->rtu == NULL) ? 0 : -1;
}

/* The program: the control law of the .conf file (its link keys are not used here). */
static int load_program(const char* path, cadmus_ctl* ctl) {
  static cadmus_ctl_file file;
  char message[512];
  static char text[CONFIG_MAX];
  size_t len;
  FILE* in = fopen(path, "rb");
  if (in == NULL) {
    fprintf(stderr, "cannot read '%s': %s\n", path, strerror(errno));
    return -1;
  }
  len = fread(text, 1, sizeof text, in);
  fclose(in);
  cadmus_ctl_file_init(&file);
  /* The file's link keys are for Protoc16 and UDP: name a device so that they check. */
  if (cadmus_ctl_file_parse(&file, path, text, len, message, sizeof message) != CADMUS_OK ||
      cadmus_ctl_file_set(&file, "modbus", 1, "device=modbus", message, sizeof message) != CADMUS_OK ||
      cadmus_ctl_file_finish(&file, message, sizeof message) != CADMUS_OK ||
      cadmus_ctl_init(ctl, &file.control, message, sizeof message) != CADMUS_OK) {
    fprintf(stderr, "%s\n", message);
    return -1;
  }
  return 0;
}

static modbus_t* connect_master(const options* o) {
  modbus_t* ctx;
  if (o->tcp != NULL) {
    char host[256];
    const char* colon = strrchr(o->tcp, ':');
    size_t n = colon == NULL ? 0 : (size_t)(colon - o->tcp);
    if (colon == NULL || n >= sizeof host) return NULL;
    memcpy(host, o->tcp, n);
    host[n] = '\0';
    ctx = modbus_new_tcp(host, atoi(colon + 1));
  } else {
    ctx = modbus_new_rtu(o->rtu, o->baud, 'N', 8, 1);
  }
  if (ctx == NULL) return NULL;
  modbus_set_slave(ctx, o->unit);
  modbus_set_response_timeout(ctx, 5, 0);
  if (modbus_connect(ctx) != 0) {
    fprintf(stderr, "cannot connect: %s\n", modbus_strerror(errno));
    modbus_free(ctx);
    return NULL;
  }
  return ctx;
}

static int width(cadmus_encoding e) { return e == CADMUS_ENCODING_FLOAT32 ? 2 : 1; }

/* The input image: every sensor register the program reads. */
static int read_inputs(modbus_t* ctx, const cadmus_ctl* ctl, uint16_t* image) {
  int i;
  for (i = 0; i < (int)ctl->config.n_axes; ++i) {
    const cadmus_codec* s = &ctl->config.axes[i].sensor;
    if (modbus_read_input_registers(ctx, s->reg, width(s->encoding), &image[s->reg]) < 0) return -1;
  }
  return 0;
}

/* The output image: each register the program wrote this scan (float32 halves together). */
static int write_outputs(modbus_t* ctx, const cadmus_ctl* ctl, const uint16_t* image) {
  int i;
  for (i = 0; i < (int)ctl->config.n_axes; ++i) {
    const cadmus_codec* c = &ctl->config.axes[i].command;
    if (modbus_write_registers(ctx, c->reg, width(c->encoding), &image[c->reg]) < 0) return -1;
  }
  return 0;
}

static void wait_next_scan(struct timespec* next, int scan_ms) {
  if (scan_ms <= 0) return;
  next->tv_nsec += (long)scan_ms * 1000000L;
  while (next->tv_nsec >= 1000000000L) {
    next->tv_nsec -= 1000000000L;
    ++next->tv_sec;
  }
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, next, NULL) == EINTR) {
  }
}

int main(int argc, char** argv) {
  static cadmus_ctl ctl;
  uint16_t inputs[CADMUS_REGISTER_COUNT] = {0}, outputs[CADMUS_REGISTER_COUNT] = {0};
  options o;
  modbus_t* ctx;
  struct timespec next;
  unsigned long scans = 0;
  int status = EXIT_FAILURE;
  if (parse_options(argc, argv, &o) != 0) {
    fputs(usage, stderr);
    return 2;
  }
  if (load_program(o.config, &ctl) != 0) return 2;
  ctx = connect_master(&o);
  if (ctx == NULL) return 3;
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (;;) {
    if (read_inputs(ctx, &ctl, inputs) != 0) {
      fprintf(stderr, "reading the inputs: %s\n", modbus_strerror(errno));
      break;
    }
    cadmus_ctl_cycle(&ctl, inputs, outputs);
    if (write_outputs(ctx, &ctl, outputs) != 0) {
      if (errno == EMBXSFAIL) { /* exception 04: the simulator's run has ended */
        printf("run over after %lu scans\n", scans);
        status = EXIT_SUCCESS;
      } else {
        fprintf(stderr, "writing the outputs: %s\n", modbus_strerror(errno));
      }
      break;
    }
    ++scans;
    wait_next_scan(&next, o.scan_ms);
  }
  modbus_close(ctx);
  modbus_free(ctx);
  return status;
}
