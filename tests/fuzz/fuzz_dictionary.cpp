// Custom dictionary files (dp_detect_def.dictionary naming a file, as
// Dictionary::writeDictionary writes them): read by cv::FileStorage in the isolated
// helper, then the codes checked and used on a small image with one square in it.
#include <vector>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
  fuzz::set_isolation(true);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string file = fuzz::write_file("dictionary.yml", data, size);
  std::vector<uint8_t> pixels(64 * 64, 255);
  for (int y = 16; y < 48; ++y)
    for (int x = 16; x < 48; ++x)
      pixels[y * 64 + x] = (x < 20 || x >= 44 || y < 20 || y >= 44) ? 0 : 255;
  const dp_image image = {pixels.data(), 64, 64, 64, DP_PIXEL_GRAY8};
  dp_detect_def def;
  dp_detect_def_init(&def);
  def.dictionary = file.c_str();
  size_t count = 0;
  fuzz::require_expected(dp_detect_markers(&image, &def, nullptr, 0, &count), "dp_detect_markers");
  return 0;
}
