#include "core/json_fields.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace dp::json_fields {

namespace {

// The DOM parser, plus the path of the value being parsed, for messages: nlohmann
// reports a number overflow without saying where it stands.
class PathSax : public nlohmann::detail::json_sax_dom_parser<json> {
  using Base = nlohmann::detail::json_sax_dom_parser<json>;
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
  };

 public:
  PathSax(json &root, const std::string &syntax_label) : Base(root, true), label_(syntax_label) {}

  bool null() { return value(Base::null()); }
  bool boolean(bool v) { return value(Base::boolean(v)); }
  bool number_integer(json::number_integer_t v) { return value(Base::number_integer(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return value(Base::number_unsigned(v)); }
  bool number_float(json::number_float_t v, const json::string_t &s) {
    return value(Base::number_float(v, s));
  }
  bool string(json::string_t &v) { return value(Base::string(v)); }
  bool binary(json::binary_t &v) { return value(Base::binary(v)); }
  bool start_object(std::size_t n) {
    stack_.push_back({false, 0, ""});
    return Base::start_object(n);
  }
  bool key(json::string_t &k) {
    stack_.back().key = k;
    return Base::key(k);
  }
  bool end_object() {
    stack_.pop_back();
    return value(Base::end_object());
  }
  bool start_array(std::size_t n) {
    stack_.push_back({true, 0, ""});
    return Base::start_array(n);
  }
  bool end_array() {
    stack_.pop_back();
    return value(Base::end_array());
  }
  template <class Exception>
  bool parse_error(std::size_t pos, const std::string &token, const Exception &ex) {
    if (ex.id == 406)  // out_of_range.406: number overflow
      throw Error(DP_ERR_PARSE, (stack_.empty() ? std::string("the document") : path()) +
                                    ": the number " + excerpt(token) +
                                    " is beyond the range of a double");
    std::string msg = ex.what();
    // "[json.exception.parse_error.101] parse error at line L, column C: ..."; keep the
    // rest, whose "last read: '...'" quotes user data.
    const std::size_t cut = msg.find("] ");
    if (cut != std::string::npos) msg = msg.substr(cut + 2);
    throw Error(DP_ERR_PARSE, label_ + ": " + excerpt(msg, 240));
    (void)pos;
  }

 private:
  bool value(bool ok) {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
    return ok;
  }
  std::string path() const {
    std::string p;
    for (const Frame &f : stack_) p = f.array ? index(p, f.index) : field(p, excerpt(f.key, 40));
    return p;
  }
  std::vector<Frame> stack_;
  std::string label_;
};

}  // namespace

json parse_json(const std::string &text, const std::string &syntax_label) {
  json root;
  PathSax sax(root, syntax_label);
  json::sax_parse(text, &sax);
  return root;
}

std::string describe(const json &j) {
  switch (j.type()) {
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array of " + std::to_string(j.size());
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::null:
      return "null";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

std::string field(const std::string &where, const std::string &key) {
  return where.empty() ? key : where + "." + key;
}

std::string index(const std::string &where, size_t i) {
  return where + "[" + std::to_string(i) + "]";
}

const json *optional_member(const json &obj, const std::string &key, const std::string &where) {
  require(obj.is_object(), DP_ERR_PARSE,
          (where.empty() ? std::string("the document") : where) + ": expected an object, got " +
              describe(obj));
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const json &member(const json &obj, const std::string &key, const std::string &where) {
  const json *m = optional_member(obj, key, where);
  require(m != nullptr, DP_ERR_PARSE, field(where, key) + ": missing");
  return *m;
}

std::string as_string(const json &j, const std::string &where) {
  require(j.is_string(), DP_ERR_PARSE, where + ": expected a string, got " + describe(j));
  return j.get<std::string>();
}

double as_number(const json &j, const std::string &where) {
  require(j.is_number(), DP_ERR_PARSE, where + ": expected a number, got " + describe(j));
  const double v = j.get<double>();
  require(std::isfinite(v), DP_ERR_NOT_FINITE, where + ": the number is not finite");
  return v;
}

std::vector<double> as_numbers(const json &j, size_t n, const std::string &where) {
  const std::string expected = where + ": expected " + std::to_string(n) + " numbers, got ";
  require(j.is_array() && j.size() == n, DP_ERR_PARSE, expected + describe(j));
  std::vector<double> v;
  for (size_t i = 0; i < n; ++i) {
    require(j[i].is_number(), DP_ERR_PARSE,
            expected + "an array whose element " + std::to_string(i) + " is " + describe(j[i]));
    v.push_back(as_number(j[i], index(where, i)));
  }
  return v;
}

namespace {

Isometry matrix_pose(const json &m, const std::string &where, double unit) {
  const std::vector<double> v = as_numbers(m, 16, where);
  require(v[12] == 0 && v[13] == 0 && v[14] == 0 && v[15] == 1, DP_ERR_PARSE,
          where + ": the last row must be 0 0 0 1");
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = v[4 * r + c];
  require_rotation(R, where);
  Isometry T = Isometry::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(v[3], v[7], v[11]) * unit;
  return T;
}

}  // namespace

Isometry as_pose(const json &j, const std::string &where, double unit) {
  static const char *const keys[] = {"xyz", "rpy", "rpy_deg", "quat_wxyz", "matrix"};
  require(j.is_object(), DP_ERR_PARSE, where + ": expected a pose object, got " + describe(j));
  for (const auto &kv : j.items())
    require(std::find(std::begin(keys), std::end(keys), kv.key()) != std::end(keys), DP_ERR_PARSE,
            where + ": unknown key \"" + kv.key() +
                "\" (a pose has \"xyz\" with one of \"rpy\", \"rpy_deg\", \"quat_wxyz\"; or "
                "\"matrix\")");
  if (const json *m = optional_member(j, "matrix", where)) {
    require(j.size() == 1, DP_ERR_PARSE,
            where + ": \"matrix\" cannot be combined with other pose keys");
    return matrix_pose(*m, field(where, "matrix"), unit);
  }
  const std::vector<double> xyz = as_numbers(member(j, "xyz", where), 3, field(where, "xyz"));
  Isometry T = Isometry::Identity();
  T.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]) * unit;
  const json *rpy = optional_member(j, "rpy", where);
  const json *deg = optional_member(j, "rpy_deg", where);
  const json *quat = optional_member(j, "quat_wxyz", where);
  require((rpy != nullptr) + (deg != nullptr) + (quat != nullptr) <= 1, DP_ERR_PARSE,
          where + ": give only one of \"rpy\", \"rpy_deg\", \"quat_wxyz\"");
  if (rpy || deg) {
    std::vector<double> a = as_numbers(rpy ? *rpy : *deg, 3, field(where, rpy ? "rpy" : "rpy_deg"));
    if (deg)
      for (double &x : a) x *= M_PI / 180.0;
    T.linear() = rpy_to_matrix(a[0], a[1], a[2]);
  } else if (quat) {
    const std::string w = field(where, "quat_wxyz");
    T.linear() = quat_from_wxyz(as_numbers(*quat, 4, w).data(), w).toRotationMatrix();
  }
  return T;
}

}  // namespace dp::json_fields
