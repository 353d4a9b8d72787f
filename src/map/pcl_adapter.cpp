#include "rampart/map/pcl_adapter.hpp"

#include <pcl/ModelCoefficients.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Geometry>
#include <cstdlib>

#include "map/cloud_header_internal.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"

namespace rampart::map {

namespace {

// PCL prints its own errors on stderr before returning failure; we say what went wrong in one line.
struct QuietPcl {
  QuietPcl() : saved(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(saved); }
  pcl::console::VERBOSITY_LEVEL saved;
};

}  // namespace

PointCloud ReadPointCloud(const std::filesystem::path& path) {
  const std::string ext = LowerExtension(path);
  RAMPART_THROW_IF(ext != "pcd" && ext != "ply", SourceLocation{path.string()},
                   "expected a .pcd or .ply point cloud, got '.{}'", ext);
  const std::string problem = ext == "pcd" ? internal::CheckPcdHeader(ReadFileToString(path))
                                           : internal::CheckPlyHeader(ReadFileToString(path));
  RAMPART_THROW_IF(!problem.empty(), SourceLocation{path.string()}, "{}", problem);
  pcl::PCLPointCloud2 blob;
  int rc = -1;
  {
    QuietPcl quiet;
    try {
      if (ext == "pcd") {
        pcl::PCDReader reader;
        rc = reader.read(path.string(), blob);
      } else {
        pcl::PLYReader reader;
        rc = reader.read(path.string(), blob);
      }
    } catch (const std::exception& e) {
      RAMPART_THROW(SourceLocation{path.string()}, "corrupt {} file: {}", ext, e.what());
    }
  }
  RAMPART_THROW_IF(rc < 0, SourceLocation{path.string()},
                   "corrupt or truncated {} file (the PCL reader failed with code {})", ext, rc);
  bool has_x = false, has_y = false, has_z = false;
  for (const auto& f : blob.fields) {
    has_x |= f.name == "x";
    has_y |= f.name == "y";
    has_z |= f.name == "z";
  }
  RAMPART_THROW_IF(!(has_x && has_y && has_z), SourceLocation{path.string()},
                   "the cloud has no x, y, z fields");
  const std::size_t expected = static_cast<std::size_t>(blob.width) * blob.height * blob.point_step;
  RAMPART_THROW_IF(blob.data.size() < expected, SourceLocation{path.string()},
                   "truncated: {} bytes of point data, header promises {}", blob.data.size(),
                   expected);
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(blob, xyz);
  PointCloud out;
  out.reserve(xyz.size());
  for (const auto& p : xyz.points) out.emplace_back(p.x, p.y, p.z);
  return out;
}

FloorFit LevelFloor(PointCloud& cloud, const LevelOptions& options) {
  // RANSAC runs on an evenly strided subsample: the dominant plane of 30 000 points is the dominant
  // plane of the cloud, found about 10x faster on a Kinect frame
  auto pcl_cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::size_t finite = 0;
  for (const auto& p : cloud) finite += p.allFinite();
  const std::size_t stride = std::max<std::size_t>(1, finite / options.max_ransac_points);
  pcl_cloud->reserve(finite / stride + 1);
  std::size_t k = 0;
  for (const auto& p : cloud) {
    if (!p.allFinite()) continue;
    if (k++ % stride == 0) pcl_cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  RAMPART_THROW_IF(pcl_cloud->size() < 3, SourceLocation{"--level-floor"},
                   "needs at least 3 finite points, the cloud has {}", pcl_cloud->size());

  // RANSAC: largest plane first; the floor is the largest one that is not a wall. Remove each
  // candidate's inliers and retry a few times if the largest plane is near vertical.
  std::srand(
      static_cast<unsigned>(options.seed));  // PCL's SAC uses rand(); seed it for repeatability
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(options.distance_threshold_m);
  seg.setMaxIterations(options.max_iterations);

  // a camera looks roughly level: "up" is -y in a camera frame (y down), +z in a world frame. We
  // accept the largest plane whose normal is within 45° of either guess' axis line.
  const std::size_t n_total = pcl_cloud->size();
  auto remaining = pcl_cloud;
  for (int attempt = 0; attempt < 5 && remaining->size() >= 3; ++attempt) {
    pcl::ModelCoefficients coeffs;
    pcl::PointIndices inliers;
    seg.setInputCloud(remaining);
    seg.segment(inliers, coeffs);
    if (inliers.indices.size() < std::max<std::size_t>(3, n_total / 20)) break;
    Eigen::Vector3d n(coeffs.values[0], coeffs.values[1], coeffs.values[2]);
    double d = coeffs.values[3];
    const double norm = n.norm();
    n /= norm;
    d /= norm;
    const bool horizontal_in_world = std::abs(n.z()) > std::cos(kPi / 4);
    const bool horizontal_in_camera = std::abs(n.y()) > std::cos(kPi / 4);
    if (horizontal_in_world || horizontal_in_camera) {
      // orient the normal towards the side with more points (the room is above the floor)
      std::size_t above = 0;
      for (const auto& p : *pcl_cloud) {
        if (n.dot(Eigen::Vector3d(p.x, p.y, p.z)) + d > options.distance_threshold_m) ++above;
      }
      if (above < n_total / 2) {
        // most points are on the negative side: flip
        n = -n;
        d = -d;
      }
      FloorFit fit;
      fit.plane << n, d;
      for (const auto& p : cloud) {
        if (p.allFinite() &&
            std::abs(n.dot(p.cast<double>()) + d) <= options.distance_threshold_m) {
          ++fit.inliers;
        }
      }
      // rotation taking n to +z, then shift so the plane is z = 0
      const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(n, Eigen::Vector3d::UnitZ());
      Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
      t.topLeftCorner<3, 3>() = q.toRotationMatrix();
      t(2, 3) = d;  // a point p on the plane has n·p = -d, so z' = n·p + d = 0
      fit.transform = t;
      const Eigen::Matrix4f tf = t.cast<float>();
      for (auto& p : cloud) {
        if (!p.allFinite()) continue;
        p = (tf.topLeftCorner<3, 3>() * p + tf.topRightCorner<3, 1>()).eval();
      }
      return fit;
    }
    // a wall: drop its inliers and look again
    auto rest = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::vector<bool> is_inlier(remaining->size(), false);
    for (int i : inliers.indices) is_inlier[i] = true;
    for (std::size_t i = 0; i < remaining->size(); ++i) {
      if (!is_inlier[i]) rest->push_back((*remaining)[i]);
    }
    remaining = rest;
  }
  RAMPART_THROW(SourceLocation{"--level-floor"},
                "no floor plane found: no roughly horizontal plane holds 5% of the points");
}

}  // namespace rampart::map
