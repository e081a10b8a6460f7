#include "vision/bundle_adjustment.hpp"

#include <cholmod.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "core/stop.hpp"

namespace dp::vision {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat26 = Eigen::Matrix<double, 2, 6>;

double huber(double e, double d) { return e <= d ? 0.5 * e * e : d * (e - 0.5 * d); }

Eigen::Matrix3d skew(const Eigen::Vector3d &v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// T * (Exp(w), v), the body-frame update of fusion.cpp, for cameras and boards alike.
Isometry retract(const Isometry &T, const Eigen::Ref<const Vec6> &delta) {
  Isometry out = T;
  const Eigen::Vector3d v = delta.head<3>(), w = delta.tail<3>();
  const double angle = w.norm();
  const Eigen::Matrix3d dR = angle > 1e-15 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                                           : Eigen::Matrix3d::Identity();
  out.linear() = Eigen::Quaterniond(T.linear() * dR).normalized().toRotationMatrix();
  out.translation() = T.translation() + T.linear() * v;
  return out;
}

// Unknowns: 6 per camera 1..n-1 (blocks 0..n-2), then 6 per board pose.
struct Layout {
  size_t cameras = 0, frames = 0;
  size_t blocks() const { return cameras - 1 + frames; }
  size_t camera_block(size_t c) const { return c - 1; }  // c >= 1
  size_t frame_block(size_t f) const { return cameras - 1 + f; }
};

struct Normal {
  std::vector<Mat6> diag;                              // per block
  std::map<std::pair<size_t, size_t>, Mat6> coupling;  // (camera block, frame block)
  Eigen::VectorXd g;                                   // J^T W r
  double cost = 0;
  std::vector<double> camera_sq;
  std::vector<size_t> camera_n;
  size_t behind = 0;
};

Normal linearise(const Layout &lay, const std::vector<Camera> &cameras,
                 const std::vector<Isometry> &boards, const std::vector<BoardObservation> &obs,
                 double delta, bool with_jacobians) {
  Normal N;
  N.camera_sq.assign(lay.cameras, 0.0);
  N.camera_n.assign(lay.cameras, 0);
  if (with_jacobians) {
    N.diag.assign(lay.blocks(), Mat6::Zero());
    N.g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * lay.blocks()));
  }
  std::vector<double> jac;
  for (const BoardObservation &o : obs) {
    const Isometry camera_T_board = cameras[o.camera].world_T_camera.inverse() * boards[o.frame];
    const Eigen::Matrix3d R = camera_T_board.linear();
    std::vector<Eigen::Vector3d> pc(o.board_points.size());
    for (size_t i = 0; i < pc.size(); ++i) pc[i] = camera_T_board * o.board_points[i];
    const auto px =
        with_jacobians ? project(cameras[o.camera], pc, jac) : project(cameras[o.camera], pc);
    Mat6 Hcc = Mat6::Zero(), Hbb = Mat6::Zero(), Hcb = Mat6::Zero();
    Vec6 gc = Vec6::Zero(), gb = Vec6::Zero();
    for (size_t i = 0; i < pc.size(); ++i) {
      if (pc[i].z() <= 1e-6) {  // a seed this wrong cannot be linearised: priced out
        ++N.behind;
        N.cost += 1e6;
        continue;
      }
      const Eigen::Vector2d r = px[i] - o.pixels[i];
      const double e = r.norm();
      N.cost += huber(e, delta);
      N.camera_sq[o.camera] += e * e;
      ++N.camera_n[o.camera];
      if (!with_jacobians) continue;
      const double w = e <= delta ? 1.0 : delta / e;
      const Eigen::Map<const Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> dpx(&jac[6 * i]);
      // p_c = c_T_w * w_T_b * X. Camera update: dp_c = -v + p_c x w. Board update:
      // dp_c = R_cb v - R_cb [X]x w.
      Eigen::Matrix<double, 3, 6> dcam, dboard;
      dcam.leftCols<3>() = -Eigen::Matrix3d::Identity();
      dcam.rightCols<3>() = skew(pc[i]);
      dboard.leftCols<3>() = R;
      dboard.rightCols<3>() = -R * skew(o.board_points[i]);
      const Mat26 Jc = dpx * dcam, Jb = dpx * dboard;
      Hbb.noalias() += w * Jb.transpose() * Jb;
      gb.noalias() += w * Jb.transpose() * r;
      if (o.camera > 0) {
        Hcc.noalias() += w * Jc.transpose() * Jc;
        Hcb.noalias() += w * Jc.transpose() * Jb;
        gc.noalias() += w * Jc.transpose() * r;
      }
    }
    if (!with_jacobians) continue;
    const size_t fb = lay.frame_block(o.frame);
    N.diag[fb] += Hbb;
    N.g.segment<6>(static_cast<Eigen::Index>(6 * fb)) += gb;
    if (o.camera > 0) {
      const size_t cb = lay.camera_block(o.camera);
      N.diag[cb] += Hcc;
      N.g.segment<6>(static_cast<Eigen::Index>(6 * cb)) += gc;
      auto it = N.coupling.emplace(std::make_pair(cb, fb), Mat6::Zero()).first;
      it->second += Hcb;
    }
  }
  return N;
}

// The damped normal equations in CHOLMOD: analysed once (the pattern never changes),
// factorised at every step.
class SparseSolver {
 public:
  SparseSolver() {
    cholmod_start(&c_);
    c_.print = 0;  // failures are reported through dp::Error
  }
  ~SparseSolver() {
    cholmod_free_factor(&factor_, &c_);
    cholmod_finish(&c_);
  }
  SparseSolver(const SparseSolver &) = delete;
  SparseSolver &operator=(const SparseSolver &) = delete;

  // Solves (H + lambda diag(H)) x = -g; false if not positive definite.
  bool solve(const Normal &N, double lambda, Eigen::VectorXd &x) {
    const size_t blocks = N.diag.size(), n = 6 * blocks;
    const size_t nnz = 21 * blocks + 36 * N.coupling.size();
    cholmod_triplet *t = cholmod_allocate_triplet(n, n, nnz, 1, CHOLMOD_REAL, &c_);
    check(t, "allocate_triplet");
    auto *ti = static_cast<int *>(t->i);
    auto *tj = static_cast<int *>(t->j);
    auto *tx = static_cast<double *>(t->x);
    size_t k = 0;
    auto add = [&](size_t i, size_t j, double v) {  // upper triangle: i <= j
      ti[k] = static_cast<int>(i), tj[k] = static_cast<int>(j), tx[k] = v;
      ++k;
    };
    for (size_t b = 0; b < blocks; ++b)
      for (int col = 0; col < 6; ++col)
        for (int row = 0; row <= col; ++row) {
          double v = N.diag[b](row, col);
          if (row == col) v += lambda * v + 1e-12;
          add(6 * b + row, 6 * b + col, v);
        }
    for (const auto &[key, H] : N.coupling)  // camera blocks precede frame blocks
      for (int col = 0; col < 6; ++col)
        for (int row = 0; row < 6; ++row)
          add(6 * key.first + row, 6 * key.second + col, H(row, col));
    t->nnz = k;
    cholmod_sparse *a = cholmod_triplet_to_sparse(t, k, &c_);
    cholmod_free_triplet(&t, &c_);
    check(a, "triplet_to_sparse");
    if (!factor_) {
      factor_ = cholmod_analyze(a, &c_);
      if (!factor_) cholmod_free_sparse(&a, &c_);
      check(factor_, "analyze");
    }
    cholmod_factorize(a, factor_, &c_);
    const bool posdef = c_.status != CHOLMOD_NOT_POSDEF;
    if (!posdef || c_.status < 0) {
      cholmod_free_sparse(&a, &c_);
      if (posdef) check(nullptr, "factorize");
      return false;
    }
    cholmod_dense *b = cholmod_allocate_dense(n, 1, n, CHOLMOD_REAL, &c_);
    if (!b) cholmod_free_sparse(&a, &c_);
    check(b, "allocate_dense");
    auto *bx = static_cast<double *>(b->x);
    for (size_t i = 0; i < n; ++i) bx[i] = -N.g[static_cast<Eigen::Index>(i)];
    cholmod_dense *sol = cholmod_solve(CHOLMOD_A, factor_, b, &c_);
    cholmod_free_dense(&b, &c_);
    cholmod_free_sparse(&a, &c_);
    check(sol, "solve");
    x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double *>(sol->x),
                                          static_cast<Eigen::Index>(n));
    cholmod_free_dense(&sol, &c_);
    return x.allFinite();
  }

 private:
  void check(const void *result, const char *step) {
    if (c_.status == CHOLMOD_OUT_OF_MEMORY)
      throw Error(DP_ERR_OUT_OF_MEMORY,
                  std::string("bundle adjustment: CHOLMOD ran out of memory in ") + step);
    if (!result || c_.status < 0)
      throw Error(DP_ERR_INTERNAL, std::string("bundle adjustment: CHOLMOD ") + step +
                                       " failed (status " + std::to_string(c_.status) + ")");
  }

  cholmod_common c_;
  cholmod_factor *factor_ = nullptr;
};

}  // namespace

BundleResult adjust_rig(std::vector<Camera> &cameras, std::vector<Isometry> &world_T_boards,
                        const std::vector<BoardObservation> &observations,
                        const BundleOptions &options) {
  require(options.huber_px > 0 && options.max_iterations >= 0, DP_ERR_OUT_OF_RANGE,
          "bundle adjustment: huber_px must be > 0 and max_iterations >= 0");
  require(!cameras.empty(), DP_ERR_INVALID_ARGUMENT, "bundle adjustment without cameras");
  Layout lay{cameras.size(), world_T_boards.size()};
  std::vector<size_t> camera_seen(lay.cameras, 0), frame_seen(lay.frames, 0);
  for (const BoardObservation &o : observations) {
    require(
        o.camera < lay.cameras && o.frame < lay.frames && o.board_points.size() == o.pixels.size(),
        DP_ERR_INVALID_ARGUMENT,
        "bundle adjustment: an observation with a bad camera, frame or point count");
    camera_seen[o.camera] += o.pixels.size();
    frame_seen[o.frame] += o.pixels.size();
  }
  for (size_t c = 0; c < lay.cameras; ++c)
    require(camera_seen[c] >= 4, DP_ERR_INVALID_ARGUMENT,
            "bundle adjustment: camera " + std::to_string(c) + " has fewer than 4 board corners");
  for (size_t f = 0; f < lay.frames; ++f)
    require(frame_seen[f] >= 4, DP_ERR_INVALID_ARGUMENT,
            "bundle adjustment: board pose " + std::to_string(f) + " has fewer than 4 corners");

  auto rms_of = [](const Normal &N) {
    double s = 0;
    size_t n = 0;
    for (size_t c = 0; c < N.camera_sq.size(); ++c) s += N.camera_sq[c], n += N.camera_n[c];
    return n ? std::sqrt(s / static_cast<double>(n)) : HUGE_VAL;
  };
  BundleResult result;
  SparseSolver solver;
  Normal N = linearise(lay, cameras, world_T_boards, observations, options.huber_px, true);
  result.initial_rms_px = rms_of(N);
  double lambda = 1e-4;
  int it = 0;
  for (; it < options.max_iterations && lay.blocks() > 0; ++it) {
    bool accepted = false;
    const double before = N.cost;
    double step_norm = 0;
    for (int attempt = 0; attempt < 10 && !accepted; ++attempt) {
      stop_if(options.limits, "adjusting the rig (bundle adjustment)");
      Eigen::VectorXd x;
      if (!solver.solve(N, lambda, x)) {
        lambda *= 10;
        continue;
      }
      std::vector<Camera> cams = cameras;
      std::vector<Isometry> boards = world_T_boards;
      for (size_t c = 1; c < lay.cameras; ++c)
        cams[c].world_T_camera =
            retract(cams[c].world_T_camera,
                    x.segment<6>(static_cast<Eigen::Index>(6 * lay.camera_block(c))));
      for (size_t f = 0; f < lay.frames; ++f)
        boards[f] =
            retract(boards[f], x.segment<6>(static_cast<Eigen::Index>(6 * lay.frame_block(f))));
      Normal next = linearise(lay, cams, boards, observations, options.huber_px, true);
      if (next.cost <= N.cost) {
        cameras = std::move(cams);
        world_T_boards = std::move(boards);
        N = std::move(next);
        lambda = std::max(1e-9, lambda * 0.1);
        step_norm = x.norm();
        accepted = true;
      } else {
        lambda *= 10;
      }
    }
    if (!accepted || step_norm < 1e-10 || before - N.cost <= 1e-12 * before) break;
  }
  result.iterations = it;
  result.final_rms_px = rms_of(N);
  for (size_t c = 0; c < lay.cameras; ++c) {
    result.corners.push_back(N.camera_n[c]);
    result.rms_px.push_back(
        N.camera_n[c] ? std::sqrt(N.camera_sq[c] / static_cast<double>(N.camera_n[c])) : HUGE_VAL);
  }
  return result;
}

}  // namespace dp::vision
