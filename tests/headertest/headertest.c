/* Compiled with -std=c99 -Wall -Wextra -pedantic -Werror: the header alone must pass. */
#include "demoplan.h"

int headertest_c99(void);
int headertest_c99(void) {
  dp_rank_def def;
  dp_rank_def_init(&def);
  return (int)def.struct_size + DP_VERSION_NUMBER + (int)sizeof(dp_keypose) +
         (int)sizeof(dp_contact);
}
