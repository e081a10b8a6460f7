// Bytes handed back by the isolated loader (core/isolated_loader.hpp): a writer that
// appends plain values, and a reader that checks every length against what is left, so a
// short or forged reply is a PARSE error, never an over-read or a huge allocation.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

#include "core/error.hpp"

namespace dp::wire {

class Writer {
 public:
  template <typename T>
  void put(const T &v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char *>(&v), sizeof v);
  }
  void put_bytes(const void *p, size_t n) { out_.append(static_cast<const char *>(p), n); }
  std::string &&take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  // `what` names the reply in messages ("mesh file 'x.ply'").
  Reader(const std::string &bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof v), sizeof v);
    return v;
  }
  // Throws PARSE unless `count` items of `size` bytes are left: called before the caller
  // allocates for them, so a forged count cannot ask for memory.
  uint64_t require_items(uint64_t count, size_t size) const {
    require(size == 0 || count <= left() / size, DP_ERR_PARSE,
            what_ + ": the isolated loader's reply is shorter than the " + std::to_string(count) +
                " items it declares");
    return count;
  }
  // Copies count items of size `size` into p.
  void get_array(void *p, uint64_t count, size_t size) {
    require_items(count, size);
    if (count) std::memcpy(p, take(count * size), count * size);
  }
  uint64_t left() const { return bytes_.size() - pos_; }
  void expect_end() const {
    require(left() == 0, DP_ERR_PARSE,
            what_ + ": the isolated loader's reply has " + std::to_string(left()) +
                " bytes after its end");
  }

 private:
  const char *take(size_t n) {
    require(n <= left(), DP_ERR_PARSE, what_ + ": the isolated loader's reply is truncated");
    const char *p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  const std::string &bytes_;
  std::string what_;
  size_t pos_ = 0;
};

}  // namespace dp::wire
