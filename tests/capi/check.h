/* Minimal assertion helpers for the C API tests (C99, no framework). Each failed check
 * prints where and why; main() returns the failure count so ctest sees it. */
#ifndef DP_TEST_CHECK_H
#define DP_TEST_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "demoplan.h"

static int dp_test_failures = 0;
static int dp_test_checks = 0;

#define CHECK(cond)                                                            \
  do {                                                                         \
    ++dp_test_checks;                                                          \
    if (!(cond)) {                                                             \
      ++dp_test_failures;                                                      \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                          \
  } while (0)

/* The call must return `expected`; a failure also prints dp_last_error(). */
#define CHECK_STATUS(call, expected)                                                              \
  do {                                                                                            \
    dp_status s_ = (call);                                                                        \
    ++dp_test_checks;                                                                             \
    if (s_ != (expected)) {                                                                       \
      ++dp_test_failures;                                                                         \
      fprintf(stderr, "%s:%d: %s returned %s, expected %s; last error: %s\n", __FILE__, __LINE__, \
              #call, dp_status_string(s_), dp_status_string(expected), dp_last_error());          \
    }                                                                                             \
  } while (0)

/* The last error message must contain `needle`. */
#define CHECK_MESSAGE(needle)                                                                     \
  do {                                                                                            \
    ++dp_test_checks;                                                                             \
    if (!strstr(dp_last_error(), (needle))) {                                                     \
      ++dp_test_failures;                                                                         \
      fprintf(stderr, "%s:%d: last error '%s' lacks '%s'\n", __FILE__, __LINE__, dp_last_error(), \
              (needle));                                                                          \
    }                                                                                             \
  } while (0)

#define CHECK_NEAR(a, b, tol) CHECK(fabs((double)(a) - (double)(b)) <= (tol))

/* Writes `text` to `file` (replacing it); a file that cannot be opened or written is a
 * failed check. */
static inline void write_text(const char *file, const char *text) {
  FILE *f = fopen(file, "wb");
  CHECK(f != NULL);
  if (!f) return;
  CHECK(fputs(text, f) >= 0);
  fclose(f);
}

static int dp_test_finish(const char *name) {
  printf("%s: %d checks, %d failed\n", name, dp_test_checks, dp_test_failures);
  printf("%d passed, %d failed\n", dp_test_checks - dp_test_failures, dp_test_failures);
  return dp_test_failures ? 1 : 0;
}

#endif
