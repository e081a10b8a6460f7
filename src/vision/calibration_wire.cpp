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
  w.put<int32_t>(d.bytes.rows);
  w.put<int32_t>(d.bytes.cols);
  const cv::Mat m = d.bytes.isContinuous() ? d.bytes : d.bytes.clone();
  w.put_bytes(m.data, m.total() * m.elemSize());
  return w.take();
}

DictionaryData decode_dictionary(const std::string &bytes, const std::string &where) {
  wire::Reader r(bytes, where);
  DictionaryData d;
  d.marker_size = r.get<int32_t>();
  d.max_correction = r.get<int32_t>();
  const auto rows = r.get<int32_t>();
  const auto cols = r.get<int32_t>();
  // The same bounds parse_dictionary_text enforces; a row holds markersize^2 bits.
  require(d.marker_size >= 2 && d.marker_size <= 16 && rows >= 1 && rows <= 100000 &&
              cols == (d.marker_size * d.marker_size + 7) / 8,
          DP_ERR_PARSE, where + ": the isolated loader's reply has a malformed dictionary");
  r.require_items(static_cast<uint64_t>(rows) * cols, 4);
  d.bytes.create(rows, cols, CV_8UC4);
  r.get_array(d.bytes.data, static_cast<uint64_t>(rows) * cols, 4);
  r.expect_end();
  return d;
}

}  // namespace dp::vision
