#include "rampart/planner/belief.hpp"

#include <cmath>

#include "rampart/common/log.hpp"

namespace rampart::planner {

const char* PieceKindName(PieceKind kind) { return kind == PieceKind::kWedge ? "wedge" : "block"; }

Belief::Belief(const Pose2& start, const std::map<int, PieceKind>& known_tags,
               BeliefOptions options)
    : options_(options),
      map_(map::ElevationMap::Covering(start.translation() + options.map_min,
                                       start.translation() + options.map_max,
                                       options.resolution_m)),
      fusion_(&map_,
              [&] {
                perception::FusionOptions f;
                f.pixel_stride = options.fusion_stride;
                return f;
              }()),
      known_tags_(known_tags) {}

void Belief::MarkFootprint(const PoseEstimate& estimate) {
  const double r = options_.footprint_radius_m;
  const double res = map_.resolution();
  const Position2 c = estimate.pose.translation();
  const int n = static_cast<int>(std::ceil(r / res));
  const map::Index ci = map_.UncheckedIndexAt(c);
  auto var = map_.Layer(map::kVarianceLayer);
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const map::Index i(ci.x() + dx, ci.y() + dy);
      if (!map_.IsInside(i)) continue;
      if ((map_.CellCenter(i) - c).norm() > r) continue;
      map_.at(i) = static_cast<float>(estimate.z_m);
      var[map_.LinearIndex(i.x(), i.y())] = 1e-6f;
    }
  }
}

void Belief::Observe(SensorInterface& sensors, const PoseEstimate& estimate) {
  ++frames_;
  const RgbdFrame front = sensors.CaptureFront();
  fusion_.Fuse(front);
  MarkFootprint(estimate);
  // coloured labels (CMVision-style blobs placed with the registered depth)
  const std::vector<perception::Blob> blobs =
      perception::DetectBlobs(front, {perception::PinkClass()}, options_.min_blob_px);
  for (const perception::Blob& b : blobs) {
    if (!b.position_world) continue;
    const Eigen::Vector3d p = *b.position_world;
    bool merged = false;
    for (SeenLabel& l : labels_) {
      if (l.color != b.color || (l.position - p).head<2>().norm() > 0.3) continue;
      l.position = (l.position * l.sightings + p) / (l.sightings + 1);
      ++l.sightings;
      l.seen_s = front.stamp_s;
      merged = true;
      break;
    }
    if (!merged) labels_.push_back({b.color, p, 1, front.stamp_s});
  }
  // tagged pieces on the downward camera
  const DownFrame down = sensors.CaptureDown();
  for (const perception::TagDetection& d : tags_.Detect(down)) {
    const auto kind = known_tags_.find(d.id);
    if (kind == known_tags_.end()) continue;  // not one of the robot's augmentation modules
    const Eigen::Vector3d t = d.world_from_tag.translation();
    // the tag's z axis points into its face: on a wedge's incline, its horizontal part points up
    // the incline (the piece's +x); on a block's top face, the tag's x axis gives the yaw mod 90°
    double yaw = d.yaw_rad();
    if (kind->second == PieceKind::kWedge) {
      const Eigen::Vector3d z = d.world_from_tag.linear().col(2);
      if (z.head<2>().norm() > 0.3) yaw = std::atan2(z.y(), z.x());
    }
    SeenPiece& s = pieces_[d.id];
    if (s.carried) continue;  // in the robot's grip: not where it will be
    if (s.tag_id < 0 || front.stamp_s - s.seen_s > 1.0 || s.sightings == 0) {
      // first sighting or a fresh look after the piece may have moved: take it as it is
      s.sightings = 0;
    }
    s.tag_id = d.id;
    s.kind = kind->second;
    const double w = 1.0 / (s.sightings + 1);
    const Position2 p(t.x(), t.y());
    const Position2 prev = s.pose.translation();
    const Position2 mean = s.sightings == 0 ? p : Position2(prev + w * (p - prev));
    const double dyaw = AngleDifference(yaw, s.pose.yaw());
    s.pose = Pose2(mean, s.sightings == 0 ? yaw : s.pose.yaw() + w * dyaw);
    s.z_top_m = t.z();
    s.seen_s = front.stamp_s;
    ++s.sightings;
  }
}

std::optional<SeenLabel> Belief::Label(const std::string& color) const {
  const SeenLabel* best = nullptr;
  for (const SeenLabel& l : labels_) {
    if (l.color != color || l.sightings < options_.min_label_sightings) continue;
    if (!best || l.sightings > best->sightings) best = &l;
  }
  if (!best) return std::nullopt;
  return *best;
}

std::size_t Belief::KnownCells() const {
  std::size_t n = 0;
  for (const float h : map_.heights()) n += std::isfinite(h) ? 1 : 0;
  return n;
}

}  // namespace rampart::planner
