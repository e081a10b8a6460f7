// Pose CSV (dp_demo_load_csv), and ranking whatever demonstration it accepts.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string path = fuzz::write_file("demo.csv", data, size);
  dp_demo *demo = nullptr;
  const dp_status s = dp_demo_load_csv(path.c_str(), &demo);
  fuzz::require_expected(s, "dp_demo_load_csv");
  fuzz::require((s == DP_OK) == (demo != nullptr), "handle and status disagree");
  if (demo) {
    fuzz::require(dp_demo_count(demo) >= 2, "a demonstration of fewer than 2 poses");
    dp_ranking *ranking = nullptr;
    fuzz::require_expected(dp_demo_rank(demo, nullptr, &ranking), "dp_demo_rank");
    dp_ranking_destroy(ranking);
    dp_demo_destroy(demo);
  }
  return 0;
}
