#include "io/pose_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/input_limits.hpp"

namespace dp {
namespace {

std::string trim(const std::string &s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string &line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

bool skippable(const std::string &line) {
  const std::string t = trim(line);
  return t.empty() || t[0] == '#';
}

// The column layout chosen from the header: index of each needed column, or -1.
struct Layout {
  int t = -1;
  int confidence = -1;
  int pos[3] = {-1, -1, -1};
  double pos_scale = 1.0;
  enum class Rot { None, Quat, Rpy, RpyDeg, Matrix } rot = Rot::None;
  int rot_cols[9] = {-1, -1, -1, -1, -1, -1, -1, -1, -1};
};

// Finds all of `names` in the header. Returns 1 if all present, 0 if none, and throws
// if only some are (a half-present group is surely a typo worth naming).
int find_group(const std::map<std::string, int> &cols, const std::vector<std::string> &names,
               int *out, const std::string &source) {
  int found = 0;
  std::string missing;
  for (size_t i = 0; i < names.size(); ++i) {
    auto it = cols.find(names[i]);
    if (it != cols.end()) {
      out[i] = it->second;
      ++found;
    } else {
      missing += (missing.empty() ? "" : ", ") + names[i];
    }
  }
  if (found == 0) return 0;
  if (found != static_cast<int>(names.size()))
    throw Error(DP_ERR_UNKNOWN_NAME,
                source + ": header has " + names[0] + "... but lacks " + missing);
  return 1;
}

Layout read_header(const std::vector<std::string> &header, const std::string &source) {
  std::map<std::string, int> cols;
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i].empty()) continue;
    if (!cols.emplace(header[i], static_cast<int>(i)).second)
      throw Error(DP_ERR_PARSE,
                  source + ": column '" + excerpt(header[i]) + "' appears twice in the header");
  }
  Layout L;
  if (cols.count("t")) L.t = cols["t"];
  if (cols.count("confidence")) L.confidence = cols["confidence"];
  const int m = find_group(cols, {"x", "y", "z"}, L.pos, source);
  int mm_cols[3];
  const int mm = find_group(cols, {"x_mm", "y_mm", "z_mm"}, mm_cols, source);
  require(m + mm == 1, DP_ERR_UNKNOWN_NAME,
          source + (m + mm == 0 ? ": header has no position columns (x,y,z or x_mm,y_mm,z_mm)"
                                : ": header has both x,y,z and x_mm,y_mm,z_mm; keep one"));
  if (mm) {
    std::copy(mm_cols, mm_cols + 3, L.pos);
    L.pos_scale = 1e-3;
  }
  struct Form {
    Layout::Rot rot;
    std::vector<std::string> names;
  };
  const Form forms[] = {
      {Layout::Rot::Quat, {"qw", "qx", "qy", "qz"}},
      {Layout::Rot::Rpy, {"roll", "pitch", "yaw"}},
      {Layout::Rot::RpyDeg, {"roll_deg", "pitch_deg", "yaw_deg"}},
      {Layout::Rot::Matrix, {"r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"}}};
  int present = 0;
  for (const Form &f : forms) {
    int idx[9];
    if (find_group(cols, f.names, idx, source)) {
      ++present;
      L.rot = f.rot;
      std::copy(idx, idx + f.names.size(), L.rot_cols);
    }
  }
  require(present == 1, DP_ERR_UNKNOWN_NAME,
          source + (present == 0 ? ": header has no orientation columns (qw,qx,qy,qz or "
                                   "roll,pitch,yaw or roll_deg,pitch_deg,yaw_deg or r11..r33)"
                                 : ": header has more than one orientation form; keep one"));
  return L;
}

double cell_number(const std::vector<std::string> &cells, int col,
                   const std::vector<std::string> &header, const std::string &where) {
  const std::string &s = cells[static_cast<size_t>(col)];
  const std::string what = where + ", column " + std::to_string(col + 1) + " '" +
                           excerpt(header[static_cast<size_t>(col)]) + "'";
  require(!s.empty(), DP_ERR_PARSE, what + ": empty cell");
  char *end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  // The whole cell: strtod stops at a NUL byte, which must not hide what follows it.
  require(end == s.c_str() + s.size(), DP_ERR_PARSE,
          what + ": '" + excerpt(s) + "' is not a number");
  // ERANGE is overflow (+-HUGE_VAL) or underflow; a denormal such as 5e-324 is a value.
  require(!(errno == ERANGE && std::isinf(v)), DP_ERR_PARSE,
          what + ": '" + excerpt(s) + "' is beyond the range of a double");
  require(std::isfinite(v), DP_ERR_NOT_FINITE, what + ": '" + excerpt(s) + "' is not finite");
  return v;
}

void row_pose(const Layout &L, const std::vector<std::string> &cells,
              const std::vector<std::string> &header, const std::string &where, double *p7) {
  auto num = [&](int col) { return cell_number(cells, col, header, where); };
  for (int k = 0; k < 3; ++k) p7[k] = num(L.pos[k]) * L.pos_scale;
  Eigen::Matrix3d R;
  switch (L.rot) {
    case Layout::Rot::Quat:
      for (int k = 0; k < 4; ++k) p7[3 + k] = num(L.rot_cols[k]);
      return;  // validated (norm) by make_demo, with the row in the message
    case Layout::Rot::Rpy:
    case Layout::Rot::RpyDeg: {
      const double s = L.rot == Layout::Rot::RpyDeg ? M_PI / 180.0 : 1.0;
      R = rpy_to_matrix(num(L.rot_cols[0]) * s, num(L.rot_cols[1]) * s, num(L.rot_cols[2]) * s);
      break;
    }
    case Layout::Rot::Matrix:
      for (int k = 0; k < 9; ++k) R(k / 3, k % 3) = num(L.rot_cols[k]);
      require_rotation(R, where);
      break;
    case Layout::Rot::None:
      throw Error(DP_ERR_INTERNAL, "pose CSV layout without orientation");
  }
  Isometry T = Isometry::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(p7[0], p7[1], p7[2]);
  pose_to7(T, p7);
}

}  // namespace

Demo parse_pose_csv(const std::string &text, const std::string &source) {
  // A UTF-8 byte-order mark (spreadsheet exports) is not part of the first column's name.
  const bool bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0;
  std::stringstream in(bom ? text.substr(3) : text);
  std::string line;
  size_t line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (!skippable(line)) {
      header = split(line);
      break;
    }
  }
  require(!header.empty(), DP_ERR_PARSE, source + ": empty file (no header row)");
  // A header that starts with a number is a file without a header row.
  {
    char *end = nullptr;
    std::strtod(header[0].c_str(), &end);
    require(!(end && *end == '\0' && !header[0].empty()), DP_ERR_PARSE,
            source + ": line " + std::to_string(line_no) +
                " looks like data; the first row must be a header naming the columns");
  }
  const Layout L = read_header(header, source);

  std::vector<double> poses, times, confidence;
  std::vector<size_t> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (skippable(line)) continue;
    const std::vector<std::string> cells = split(line);
    const std::string where = source + ": line " + std::to_string(line_no);
    require(cells.size() == header.size(), DP_ERR_PARSE,
            where + ": " + std::to_string(cells.size()) + " cells, but the header has " +
                std::to_string(header.size()));
    double p7[7];
    row_pose(L, cells, header, where, p7);
    poses.insert(poses.end(), p7, p7 + 7);
    if (L.t >= 0) times.push_back(cell_number(cells, L.t, header, where));
    if (L.confidence >= 0) confidence.push_back(cell_number(cells, L.confidence, header, where));
    rows.push_back(line_no);
  }
  const size_t n = rows.size();
  require(n >= 2, DP_ERR_TOO_FEW_POSES,
          source + ": " + std::to_string(n) + " data rows; a demonstration needs at least 2");
  try {
    return make_demo(poses.data(), L.t >= 0 ? times.data() : nullptr, n, "pose",
                     L.confidence >= 0 ? confidence.data() : nullptr);
  } catch (const Error &e) {
    // Translate "pose[i]" into the file's line number, which is what a user can find.
    std::string msg = e.what();
    const size_t a = msg.find("pose[");
    if (a != std::string::npos) {
      const size_t b = msg.find(']', a);
      const size_t i = std::stoul(msg.substr(a + 5, b - a - 5));
      msg = source + ": line " + std::to_string(rows[i]) + ": " + msg;
    }
    throw Error(e.status(), msg);
  }
}

Demo load_pose_csv(const std::string &path) {
  return parse_pose_csv(read_input_file(path, "pose CSV", input_limit(DP_INPUT_CSV)), path);
}

}  // namespace dp
