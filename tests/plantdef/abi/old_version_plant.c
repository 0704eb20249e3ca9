/* A shared object that says it is a Cadmus plant of an older interface
 * version (2): the loader must refuse it by name, reading no field beyond the
 * two that every version keeps in place. */
#include <stdint.h>

typedef struct {
  uint32_t abi_version;
  const char* name;
} old_plant_head;

static const old_plant_head head = {2u, "old_spindle"};

__attribute__((visibility("default"))) const void* cadmus_plant_entry(void) { return &head; }
