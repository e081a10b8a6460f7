#include "core/wire.hpp"
#include "vision/calibration_import.hpp"

namespace dp::vision {

std::string encode_camera(const Camera &c) {
  wire::Writer w;
  w.put(c.K);
  w.put<uint32_t>(static_cast<uint32_t>(c.dist.size()));
  w.put_bytes(c.dist.data(), c.dist.size() * sizeof(double));
  w.put<int32_t>(c.size.width);
  w.put<int32_t>(c.size.height);
  return w.take();
}

Camera decode_camera(const std::string &bytes, const std::string &where) {
  wire::Reader r(bytes, where);
  Camera c;
  c.K = r.get<cv::Matx33d>();
  const auto n = r.get<uint32_t>();
  c.dist.resize(r.require_items(n, sizeof(double)));
  r.get_array(c.dist.data(), n, sizeof(double));
  c.size.width = r.get<int32_t>();
  c.size.height = r.get<int32_t>();
  r.expect_end();
  return c;
}

std::string encode_dictionary(const DictionaryData &d) {
  wire::Writer w;
  w.put<int32_t>(d.marker_size);
  w.put<int32_t>(d.max_correction);
  w.put<uint32_t>(static_cast<uint32_t>(d.codes.size()));
  for (const std::string &code : d.codes) w.put_bytes(code.data(), code.size());
  return w.take();
}

DictionaryData decode_dictionary(const std::string &bytes, const std::string &where) {
  wire::Reader r(bytes, where);
  DictionaryData d;
  d.marker_size = r.get<int32_t>();
  d.max_correction = r.get<int32_t>();
  const auto count = r.get<uint32_t>();
  // The bounds parse_dictionary_text enforces, again: the reply is not trusted.
  require(d.marker_size >= 2 && d.marker_size <= 16 && count >= 1 && count <= 100000, DP_ERR_PARSE,
          where + ": the isolated loader's reply has a malformed dictionary");
  const size_t n = static_cast<size_t>(d.marker_size) * static_cast<size_t>(d.marker_size);
  r.require_items(count, n);
  d.codes.assign(count, std::string(n, '0'));
  for (std::string &code : d.codes) {
    r.get_array(code.data(), n, 1);
    require(code.find_first_not_of("01") == std::string::npos, DP_ERR_PARSE,
            where + ": the isolated loader's reply has a malformed marker code");
  }
  r.expect_end();
  return d;
}

}  // namespace dp::vision
