/* The vision module is loaded once, whichever threads make the first vision calls at the
 * same time: each call waits for the one load and gets its answer. */
#include <pthread.h>
#include <stdint.h>
#include <string.h>

#include "check.h"
#include "maps.h"

#define THREADS 8

static pthread_barrier_t start;

static void *first_call(void *result) {
  static uint8_t pixels[32 * 32];
  dp_image img;
  size_t count = 99;
  img.data = pixels;
  img.width = img.height = 32;
  img.stride = 32;
  img.format = DP_PIXEL_GRAY8;
  pthread_barrier_wait(&start);
  *(dp_status *)result = dp_detect_markers(&img, NULL, NULL, 0, &count);
  if (count != 0) *(dp_status *)result = DP_ERR_INTERNAL;
  return NULL;
}

int main(void) {
  pthread_t threads[THREADS];
  dp_status results[THREADS];
  int i;
  CHECK(dp_mapped("libdemoplan-vision") == 0);
  CHECK(pthread_barrier_init(&start, NULL, THREADS) == 0);
  for (i = 0; i < THREADS; ++i)
    CHECK(pthread_create(&threads[i], NULL, first_call, &results[i]) == 0);
  for (i = 0; i < THREADS; ++i) {
    CHECK(pthread_join(threads[i], NULL) == 0);
    CHECK_STATUS(results[i], DP_OK);
  }
  pthread_barrier_destroy(&start);
  CHECK(dp_mapped("libdemoplan-vision") == 1);
  return dp_test_finish("capi_vision_threads");
}
