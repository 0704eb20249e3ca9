/* Bounded message building without stdio (see text.h). */
#include "text.h"

void cadmus_text_start(cadmus_text* t, char* buf, size_t cap) {
  t->buf = buf;
  t->cap = cap;
  t->len = 0;
  if (buf != NULL && cap > 0) buf[0] = '\0';
}

static void put(cadmus_text* t, char c) {
  if (t->buf == NULL || t->len + 1 >= t->cap) return;
  t->buf[t->len++] = c;
  t->buf[t->len] = '\0';
}

void cadmus_text_str(cadmus_text* t, const char* s) {
  while (*s != '\0') put(t, *s++);
}

void cadmus_text_strn(cadmus_text* t, const char* s, size_t n) {
  size_t i;
  for (i = 0; i < n && s[i] != '\0'; ++i) put(t, s[i]);
}

void cadmus_text_uint(cadmus_text* t, uint32_t v) {
  char digits[10];
  int n = 0;
  do {
    digits[n++] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v != 0u);
  while (n > 0) put(t, digits[--n]);
}

void cadmus_text_int(cadmus_text* t, int32_t v) {
  if (v < 0) {
    put(t, '-');
    /* -(v + 1) + 1 avoids overflowing on INT32_MIN */
    cadmus_text_uint(t, (uint32_t)(-(v + 1)) + 1u);
  } else {
    cadmus_text_uint(t, (uint32_t)v);
  }
}
