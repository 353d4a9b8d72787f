#include "rampart/perception/tag_detector.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/common/zarray.h>
#include <apriltag/tag36h11.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>

#include "rampart/common/error.hpp"
#include "tag_pose_internal.hpp"

namespace rampart::perception {

namespace {

/** Orthogonal iterations per pose (what the library's estimate_tag_pose ran). */
constexpr int kPoseIterations = 50;

/** The rotation closest to @p M in the Frobenius norm (SVD, det +1). */
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& M) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

/** Object-space error sum_i |(I - F_i)(R p_i + t)|^2 (Lu et al. 2000, eq. 17). */
double ObjectSpaceError(const std::array<Eigen::Matrix3d, 4>& F,
                        const std::array<Eigen::Vector3d, 4>& p, const Eigen::Matrix3d& R,
                        const Eigen::Vector3d& t) {
  double e = 0;
  for (int i = 0; i < 4; ++i)
    e += ((Eigen::Matrix3d::Identity() - F[i]) * (R * p[i] + t)).squaredNorm();
  return e;
}

/** Lu, Hager and Mjolsness's orthogonal iteration from @p R: refines R and returns the optimal t
 * for it; @returns the object-space error. */
double OrthogonalIteration(const std::array<Eigen::Matrix3d, 4>& F,
                           const std::array<Eigen::Vector3d, 4>& p, int iterations,
                           Eigen::Matrix3d& R, Eigen::Vector3d& t) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d F_mean = Eigen::Matrix3d::Zero();
  for (const auto& f : F) F_mean += f / 4.0;
  // t(R) = 1/n (I - 1/n sum F_i)^-1 sum (F_i - I) R p_i
  const Eigen::Matrix3d G = (I - F_mean).inverse() / 4.0;
  Eigen::Vector3d p_mean = Eigen::Vector3d::Zero();
  for (const auto& q : p) p_mean += q / 4.0;
  auto optimal_t = [&](const Eigen::Matrix3d& rot) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) s += (F[i] - I) * rot * p[i];
    return Eigen::Vector3d(G * s);
  };
  t = optimal_t(R);
  double previous = ObjectSpaceError(F, p, R, t);
  for (int k = 0; k < iterations; ++k) {
    // project onto the lines of sight, then the absolute orientation of p onto those points
    std::array<Eigen::Vector3d, 4> q;
    Eigen::Vector3d q_mean = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) {
      q[i] = F[i] * (R * p[i] + t);
      q_mean += q[i] / 4.0;
    }
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 4; ++i) M += (q[i] - q_mean) * (p[i] - p_mean).transpose();
    R = NearestRotation(M);
    t = optimal_t(R);
    previous = ObjectSpaceError(F, p, R, t);
  }
  return previous;
}

}  // namespace

namespace internal {

TagPose EstimateTagPose(const std::array<Eigen::Vector2d, 4>& corners_px,
                        const planner::CameraIntrinsics& K, double tag_size_m, int iterations) {
  // AprilTag 3's corner order and tag frame: x right, y down, z into the tag
  const double s = tag_size_m / 2;
  const std::array<Eigen::Vector3d, 4> p = {Eigen::Vector3d(-s, s, 0), Eigen::Vector3d(s, s, 0),
                                            Eigen::Vector3d(s, -s, 0), Eigen::Vector3d(-s, -s, 0)};
  std::array<Eigen::Vector3d, 4> v;
  std::array<Eigen::Matrix3d, 4> F;
  for (int i = 0; i < 4; ++i) {
    v[i] = Eigen::Vector3d((corners_px[i].x() - K.cx) / K.fx, (corners_px[i].y() - K.cy) / K.fy, 1);
    F[i] = v[i] * v[i].transpose() / v[i].squaredNorm();
  }
  // initial pose from the plane homography (tag x, y) -> normalized image (DLT, h33 free)
  Eigen::Matrix<double, 8, 9> A = Eigen::Matrix<double, 8, 9>::Zero();
  for (int i = 0; i < 4; ++i) {
    const double X = p[i].x(), Y = p[i].y(), x = v[i].x(), y = v[i].y();
    A.row(2 * i) << X, Y, 1, 0, 0, 0, -x * X, -x * Y, -x;
    A.row(2 * i + 1) << 0, 0, 0, X, Y, 1, -y * X, -y * Y, -y;
  }
  const Eigen::JacobiSVD<Eigen::Matrix<double, 8, 9>> svd(A, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 9, 1> h = svd.matrixV().col(8);
  Eigen::Matrix3d H;
  H << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  double scale = 2.0 / (H.col(0).norm() + H.col(1).norm());
  if (H(2, 2) * scale < 0) scale = -scale;  // the tag is in front of the camera
  Eigen::Matrix3d R0;
  R0.col(0) = H.col(0) * scale;
  R0.col(1) = H.col(1) * scale;
  R0.col(2) = R0.col(0).cross(R0.col(1));
  TagPose best;
  best.R = NearestRotation(R0);
  best.error = OrthogonalIteration(F, p, iterations, best.R, best.t);
  // the planar ambiguity (Schweighofer and Pinz 2006): the other local minimum tilts the tag the
  // other way about the line of sight; start from the normal mirrored about that line
  const Eigen::Vector3d d = best.t.normalized();
  const Eigen::Vector3d n = best.R.col(2);
  const Eigen::Vector3d n_mirror = 2 * n.dot(d) * d - n;
  TagPose other;
  other.R = Eigen::Quaterniond::FromTwoVectors(n, n_mirror).toRotationMatrix() * best.R;
  other.error = OrthogonalIteration(F, p, iterations, other.R, other.t);
  if (other.error < best.error && other.t.z() > 0) return other;
  return best;
}

}  // namespace internal

struct TagDetector::Impl {
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;
};

TagDetector::TagDetector(TagDetectorOptions options)
    : impl_(std::make_unique<Impl>()), options_(options) {
  impl_->family = tag36h11_create();
  impl_->detector = apriltag_detector_create();
  apriltag_detector_add_family(impl_->detector, impl_->family);
  impl_->detector->quad_decimate = options.quad_decimate;
  impl_->detector->nthreads = options.threads;
  impl_->detector->refine_edges = 1;
  impl_->detector->quad_sigma = 0.0f;
}

TagDetector::~TagDetector() {
  apriltag_detector_destroy(impl_->detector);
  tag36h11_destroy(impl_->family);
}

planner::GreyImage ToGrey(const planner::ColorImage& image) {
  planner::GreyImage g;
  g.width = image.width;
  g.height = image.height;
  g.pixels.resize(static_cast<std::size_t>(g.width) * g.height);
  for (std::size_t i = 0; i < g.pixels.size(); ++i) {
    const double y =
        0.299 * image.rgb[3 * i] + 0.587 * image.rgb[3 * i + 1] + 0.114 * image.rgb[3 * i + 2];
    g.pixels[i] = static_cast<std::uint8_t>(std::lround(std::min(255.0, y)));
  }
  return g;
}

std::vector<TagDetection> TagDetector::Detect(const planner::GreyImage& image,
                                              const planner::CameraIntrinsics& K,
                                              const Eigen::Isometry3d& world_from_camera) const {
  RAMPART_THROW_IF(image.pixels.size() != std::size_t(image.width) * image.height,
                   SourceLocation{"downward frame"}, "grey image has {} pixels, not {}x{}",
                   image.pixels.size(), image.width, image.height);
  // apriltag reads through a stride; the image is contiguous, and the library does not write to it
  image_u8_t im{image.width, image.height, image.width,
                const_cast<std::uint8_t*>(image.pixels.data())};
  zarray_t* found = apriltag_detector_detect(impl_->detector, &im);
  std::vector<TagDetection> out;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det;
    zarray_get(found, i, &det);
    if (det->decision_margin < options_.min_decision_margin) continue;
    TagDetection d;
    d.id = det->id;
    d.hamming = det->hamming;
    d.decision_margin = det->decision_margin;
    d.center_px = {det->c[0], det->c[1]};
    for (int k = 0; k < 4; ++k) d.corners_px[k] = {det->p[k][0], det->p[k][1]};
    // our own estimate rather than the library's estimate_tag_pose, whose ambiguity search
    // writes to stderr ("more than one new minimum found") and is the only pose function Debian's
    // 3.3 exports
    const internal::TagPose pose =
        internal::EstimateTagPose(d.corners_px, K, options_.tag_size_m, kPoseIterations);
    d.pose_error = pose.error;
    d.camera_from_tag.linear() = pose.R;
    d.camera_from_tag.translation() = pose.t;
    d.world_from_tag = world_from_camera * d.camera_from_tag;
    out.push_back(d);
  }
  apriltag_detections_destroy(found);
  return out;
}

std::vector<TagDetection> TagDetector::Detect(const planner::DownFrame& frame) const {
  return Detect(ToGrey(frame.color), frame.intrinsics, frame.world_from_camera);
}

}  // namespace rampart::perception
