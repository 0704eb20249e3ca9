/* A bounded message builder for a library without stdio: appends text and integers to
 * a caller's buffer, always NUL-terminated, silently cut at the buffer's end. */
#ifndef CADMUS_FW_TEXT_H
#define CADMUS_FW_TEXT_H

#include <stddef.h>
#include <stdint.h>

typedef struct cadmus_text {
  char* buf; /* may be NULL: then nothing is written */
  size_t cap;
  size_t len;
} cadmus_text;

void cadmus_text_start(cadmus_text* t, char* buf, size_t cap);
void cadmus_text_str(cadmus_text* t, const char* s);
/* Appends at most n characters of s. */
void cadmus_text_strn(cadmus_text* t, const char* s, size_t n);
void cadmus_text_uint(cadmus_text* t, uint32_t v);
void cadmus_text_int(cadmus_text* t, int32_t v);

#endif
