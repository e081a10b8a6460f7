// Compiled as C++17 with -Wall -Wextra -pedantic -Werror: the header alone must pass.
// Also the released layouts (abi_layout.hpp, scripts/gen-abi-layout): a struct whose
// released fields moved fails here.
#include "abi_layout.hpp"
#include "demoplan.h"

int headertest_cxx17();
int headertest_cxx17() {
  dp_rank_def def{};
  dp_rank_def_init(&def);
  static_assert(sizeof(dp_status) == 4, "dp_status is int32_t");
  return static_cast<int>(def.struct_size) + DP_VERSION_NUMBER;
}
