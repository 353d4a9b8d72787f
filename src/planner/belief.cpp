#include "rampart/planner/belief.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "planner/gap_perception_internal.hpp"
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

namespace {

bool InClass(const std::uint8_t* rgb, const perception::ColorClass& c) {
  // the YUV of perception/color_blobs.hpp (BT.601 with offsets)
  const double r = rgb[0], g = rgb[1], b = rgb[2];
  const double y = 0.299 * r + 0.587 * g + 0.114 * b;
  const double u = -0.169 * r - 0.331 * g + 0.5 * b + 128.0;
  const double v = 0.5 * r - 0.419 * g - 0.081 * b + 128.0;
  return y >= c.y_min && y <= c.y_max && u >= c.u_min && u <= c.u_max && v >= c.v_min &&
         v <= c.v_max;
}

/** The blob's extent on the ground plane and the median depth of its pixels, when the whole blob
 * is in the frame: not touching the image border, (almost) every pixel with a depth.
 *
 * A level blob (a zone painted on a surface: its pixels' heights agree within 3 cm) is seen at a
 * grazing angle from the robot's low camera, where one pixel row covers centimetres of the
 * surface (12 cm at 1.3 m from a camera 5 cm above it): the extent is the union of the pixels'
 * footprints, each pixel's four corners cast onto the blob's plane, so that an edge lying between
 * a pink row and the next is not cut to the pink row's centre. Other blobs (a label on a vertical
 * face) take their pixels' back-projected points. */
std::optional<std::pair<Extent2, double>> BlobExtent(const RgbdFrame& f, const perception::Blob& b,
                                                     const perception::ColorClass& cls,
                                                     double max_missing) {
  const int W = f.color.width, H = f.color.height;
  if (b.u_min <= 0 || b.v_min <= 0 || b.u_max >= W - 1 || b.v_max >= H - 1) return std::nullopt;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::pair<int, int>> pixels;
  std::vector<double> zs, heights;
  int missing = 0;
  for (int v = b.v_min; v <= b.v_max; ++v) {
    for (int u = b.u_min; u <= b.u_max; ++u) {
      if (!InClass(f.color.at(u, v), cls)) continue;
      const float z = f.depth.at(u, v);
      if (!std::isfinite(z)) {
        ++missing;
        continue;
      }
      points.push_back(f.world_from_camera * (f.intrinsics.Ray(u, v) * z));
      pixels.emplace_back(u, v);
      zs.push_back(z);
      heights.push_back(points.back().z());
    }
  }
  const std::size_t n = points.size();
  if (n < 4 || missing > max_missing * static_cast<double>(n + missing)) return std::nullopt;
  auto quantile = [](std::vector<double> a, double q) {
    const std::size_t i = static_cast<std::size_t>(q * static_cast<double>(a.size() - 1));
    std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(i), a.end());
    return a[i];
  };
  const double plane_z = quantile(heights, 0.5);
  const bool level = quantile(heights, 0.95) - quantile(heights, 0.05) < 0.03;
  const Eigen::Vector3d origin = f.world_from_camera.translation();
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < n; ++i) {
    if (!level) {
      xs.push_back(points[i].x());
      ys.push_back(points[i].y());
      continue;
    }
    for (const double du : {-0.5, 0.5}) {
      for (const double dv : {-0.5, 0.5}) {
        const Eigen::Vector3d d = f.world_from_camera.linear() *
                                  f.intrinsics.Ray(pixels[i].first + du, pixels[i].second + dv);
        const double t = std::abs(d.z()) > 1e-9 ? (plane_z - origin.z()) / d.z() : -1.0;
        Eigen::Vector3d q = origin + t * d;
        // a corner ray nearly parallel to the plane: keep the pixel's own point
        if (t <= 0 || (q - points[i]).norm() > 0.3) q = points[i];
        xs.push_back(q.x());
        ys.push_back(q.y());
      }
    }
  }
  // drop the extreme 1 % on each side (a noisy depth, a mis-classified pixel at the rim)
  const double x0 = quantile(xs, 0.01), x1 = quantile(xs, 0.99);
  const double y0 = quantile(ys, 0.01), y1 = quantile(ys, 0.99);
  return std::make_pair(Extent2{Position2(x0, y0), Position2(x1, y1)}, quantile(zs, 0.5));
}

}  // namespace

std::optional<Extent2> ZoneInDownFrame(const DownFrame& f, const perception::ColorClass& cls,
                                       double plane_z_m, int min_px) {
  const int W = f.color.width, H = f.color.height;
  if (W <= 0 || H <= 0) return std::nullopt;
  const std::vector<perception::Blob> blobs = perception::DetectBlobs(f.color, {cls}, min_px);
  const perception::Blob* b = nullptr;
  for (const perception::Blob& c : blobs) {
    if (!b || c.area_px > b->area_px) b = &c;
  }
  // seen whole: a blob cut by the border is a part of the zone
  if (!b || b->u_min <= 0 || b->v_min <= 0 || b->u_max >= W - 1 || b->v_max >= H - 1)
    return std::nullopt;
  const Eigen::Vector3d origin = f.world_from_camera.translation();
  std::vector<double> xs, ys;
  for (int v = b->v_min; v <= b->v_max; ++v) {
    for (int u = b->u_min; u <= b->u_max; ++u) {
      if (!InClass(f.color.at(u, v), cls)) continue;
      for (const double du : {-0.5, 0.5}) {
        for (const double dv : {-0.5, 0.5}) {
          const Eigen::Vector3d d = f.world_from_camera.linear() * f.intrinsics.Ray(u + du, v + dv);
          if (d.z() > -1e-9) continue;  // a ray that never meets the plane below
          const double t = (plane_z_m - origin.z()) / d.z();
          if (t <= 0) continue;
          xs.push_back(origin.x() + t * d.x());
          ys.push_back(origin.y() + t * d.y());
        }
      }
    }
  }
  if (xs.size() < 4 * static_cast<std::size_t>(min_px)) return std::nullopt;
  auto quantile = [](std::vector<double> a, double q) {
    const std::size_t i = static_cast<std::size_t>(q * static_cast<double>(a.size() - 1));
    std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(i), a.end());
    return a[i];
  };
  return Extent2{Position2(quantile(xs, 0.01), quantile(ys, 0.01)),
                 Position2(quantile(xs, 0.99), quantile(ys, 0.99))};
}

bool InsideZone(const SeenLabel& zone, const Position2& p, double margin_m) {
  if (!zone.extent) return false;
  const Extent2& e = *zone.extent;
  return p.x() >= e.min.x() + margin_m && p.x() <= e.max.x() - margin_m &&
         p.y() >= e.min.y() + margin_m && p.y() <= e.max.y() - margin_m;
}

void Belief::Observe(SensorInterface& sensors, const PoseEstimate& estimate) {
  ++frames_;
  RgbdFrame front = sensors.CaptureFront();
  if (front_axis_bias_m_)
    front.world_from_camera = CorrectAlongOpticalAxis(front.world_from_camera, *front_axis_bias_m_);
  last_front_origin_ = front.world_from_camera.translation();
  last_agreement_ =
      CompareFrameWithMap(map_, front, options_.fusion_stride, options_.registration_tolerance_m);
  const bool disagrees = last_agreement_.overlap >= options_.registration_min_overlap &&
                         last_agreement_.Share() > options_.registration_max_disagreement;
  if (options_.check_registration && disagrees &&
      rejected_in_a_row_ < options_.registration_max_rejections) {
    ++rejected_frames_;
    ++rejected_in_a_row_;
  } else {
    rejected_in_a_row_ = 0;
    fusion_.Fuse(front);
  }
  MarkFootprint(estimate);
  // coloured labels (CMVision-style blobs placed with the registered depth)
  std::vector<perception::ColorClass> classes;
  for (const std::string& c : options_.label_colors)
    if (const auto cls = perception::ColorClassNamed(c)) classes.push_back(*cls);
  const std::vector<perception::Blob> blobs =
      perception::DetectBlobs(front, classes, options_.min_blob_px);
  for (const perception::Blob& b : blobs) {
    if (!b.position_world) {
      // nearer than the minimum range: where its centroid's ray meets the robot's ground
      const Eigen::Vector3d d = front.world_from_camera.linear() *
                                front.intrinsics.Ray(b.centroid_px.x(), b.centroid_px.y());
      const Eigen::Vector3d o = front.world_from_camera.translation();
      if (d.z() < -1e-6 && o.z() > estimate.z_m) {
        const double t = (estimate.z_m - o.z()) / d.z();
        NearSighting n{b.color, Position2(o.x() + t * d.x(), o.y() + t * d.y()), front.stamp_s};
        auto it = std::find_if(near_.begin(), near_.end(),
                               [&](const NearSighting& q) { return q.color == b.color; });
        if (it == near_.end())
          near_.push_back(n);
        else
          *it = n;
      }
      continue;
    }
    const Eigen::Vector3d p = *b.position_world;
    const perception::ColorClass& cls =
        *std::find_if(classes.begin(), classes.end(),
                      [&](const perception::ColorClass& c) { return c.name == b.color; });
    const auto extent = BlobExtent(front, b, cls, options_.max_missing_depth_fraction);
    SeenLabel* label = nullptr;
    for (SeenLabel& l : labels_) {
      if (l.color != b.color || (l.position - p).head<2>().norm() > 0.3) continue;
      l.position = (l.position * l.sightings + p) / (l.sightings + 1);
      ++l.sightings;
      l.seen_s = front.stamp_s;
      label = &l;
      break;
    }
    if (!label) {
      labels_.push_back({b.color, p, 1, front.stamp_s, std::nullopt, 0.0});
      label = &labels_.back();
    }
    if (extent) {
      // nearer sightings resolve the extent better: weight by the depth noise at the blob
      const double s = front.noise.Sigma(extent->second);
      const double w = 1.0 / (s * s);
      const double a = w / (label->extent_weight + w);
      if (!label->extent) {
        label->extent = extent->first;
      } else {
        label->extent->min += a * (extent->first.min - label->extent->min);
        label->extent->max += a * (extent->first.max - label->extent->max);
      }
      label->extent_weight += w;
    }
  }
  // tagged pieces on the downward camera
  last_down_ = sensors.CaptureDown();
  const DownFrame& down = *last_down_;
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
    s.inferred = false;
    ++s.sightings;
  }
  InferHiddenBlocks(estimate.z_m);
}

namespace {

// a wedge's tag sits mid-incline, 4 cm above its base: a tag a block's height (8 cm) higher
// says the wedge rests on a block, whose top face (and tag) the wedge covers
bool RestsOnABlock(const SeenPiece& w, double ground_z) {
  return w.kind == PieceKind::kWedge && !w.carried && w.sightings > 0 &&
         w.z_top_m - ground_z >= 0.10 && w.z_top_m - ground_z <= 0.14;
}

// a block (other than @p except) lies under the wedge @p w: within 5 cm of it; inferred blocks
// count only with @p inferred_too
bool BlockUnder(const std::map<int, SeenPiece>& pieces, const SeenPiece& w, bool inferred_too,
                int except = -1) {
  for (const auto& [tag, p] : pieces) {
    if (tag == except || p.kind != PieceKind::kBlock || (p.inferred && !inferred_too)) continue;
    if ((p.pose.translation() - w.pose.translation()).norm() < 0.05) return true;
  }
  return false;
}

}  // namespace

void Belief::InferHiddenBlocks(double ground_z) {
  for (const auto& [wtag, w] : pieces_) {
    if (!RestsOnABlock(w, ground_z) || BlockUnder(pieces_, w, /*inferred_too=*/true)) continue;
    // which of the unseen blocks: the one whose tag is nearest the wedge's (an owner tags the
    // pieces of one structure in sequence); a guess the later sighting of that tag corrects
    int pick = -1;
    for (const auto& [tag, kind] : known_tags_) {
      if (kind != PieceKind::kBlock || pieces_.count(tag)) continue;
      if (pick < 0 || std::abs(tag - wtag) < std::abs(pick - wtag)) pick = tag;
    }
    for (const auto& [tag, kind] : known_tags_) {
      if (tag != pick) continue;
      SeenPiece b;
      b.tag_id = tag;
      b.kind = PieceKind::kBlock;
      b.pose = w.pose;
      b.z_top_m = w.z_top_m - 0.04;
      b.seen_s = w.seen_s;
      b.sightings = 1;
      b.inferred = true;
      pieces_[tag] = b;
      break;
    }
  }
}

int Belief::FollowHiddenBlocks(double ground_z, double max_m) {
  // the wedges an inferred block may be under (InferHiddenBlocks' test): resting a block's
  // height up, and not on a block seen there (that one is under it)
  std::vector<int> wedges;
  for (const auto& [wtag, w] : pieces_)
    if (RestsOnABlock(w, ground_z) && !BlockUnder(pieces_, w, /*inferred_too=*/false))
      wedges.push_back(wtag);
  // each inferred block to its nearest such wedge within max_m, nearest pairs first, one block
  // under one wedge
  struct Pair {
    double d;
    int block, wedge;
  };
  std::vector<Pair> pairs;
  for (const auto& [btag, b] : pieces_) {
    if (!b.inferred || b.carried || b.used) continue;
    for (const int wtag : wedges) {
      const double d = (pieces_.at(wtag).pose.translation() - b.pose.translation()).norm();
      if (d <= max_m) pairs.push_back({d, btag, wtag});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::set<int> blocks_done, wedges_done;
  int moved = 0;
  for (const Pair& pr : pairs) {
    if (blocks_done.count(pr.block) || wedges_done.count(pr.wedge)) continue;
    blocks_done.insert(pr.block);
    wedges_done.insert(pr.wedge);
    SeenPiece& b = pieces_.at(pr.block);
    const SeenPiece& under = pieces_.at(pr.wedge);
    if ((under.pose.translation() - b.pose.translation()).norm() > 1e-9 ||
        std::abs(AngleDifference(under.pose.yaw(), b.pose.yaw())) > 1e-9)
      ++moved;
    b.pose = under.pose;
    b.z_top_m = under.z_top_m - 0.04;
    b.seen_s = under.seen_s;
  }
  return moved;
}

FrameAgreement CompareFrameWithMap(const map::ElevationMap& map, const RgbdFrame& frame, int stride,
                                   double tolerance_m) {
  FrameAgreement a;
  const CameraIntrinsics& K = frame.intrinsics;
  if (frame.depth.width != K.width || frame.depth.height != K.height ||
      frame.depth.depth_m.size() != std::size_t(K.width) * K.height ||
      !map.HasLayer(map::kCountLayer))
    return a;
  const Eigen::Matrix3d R = frame.world_from_camera.linear();
  const Eigen::Vector3d t = frame.world_from_camera.translation();
  std::vector<std::pair<std::size_t, float>> highest;  // cell, highest point of this frame
  std::vector<std::int32_t> slot(map.num_cells(), -1);
  stride = std::max(1, stride);
  for (int v = 0; v < K.height; v += stride) {
    for (int u = 0; u < K.width; u += stride) {
      const float d = frame.depth.at(u, v);
      if (!std::isfinite(d) || d <= 0) continue;
      const Eigen::Vector3d p = t + static_cast<double>(d) * (R * K.Ray(u, v));
      const map::Index idx = map.UncheckedIndexAt(p.head<2>());
      if (!map.IsInside(idx)) continue;
      const std::size_t i = map.LinearIndex(idx.x(), idx.y());
      if (slot[i] < 0) {
        slot[i] = static_cast<std::int32_t>(highest.size());
        highest.emplace_back(i, static_cast<float>(p.z()));
      } else {
        float& h = highest[slot[i]].second;
        h = std::max(h, static_cast<float>(p.z()));
      }
    }
  }
  const std::span<const float> heights = map.heights();
  const std::span<const float> count = map.Layer(map::kCountLayer);
  for (const auto& [i, z] : highest) {
    if (!std::isfinite(heights[i]) || !(count[i] >= 2)) continue;
    ++a.overlap;
    if (std::abs(z - heights[i]) > tolerance_m) ++a.disagree;
  }
  return a;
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

std::vector<SeenLabel> Belief::TakeLabels(const std::string& color) {
  std::vector<SeenLabel> taken;
  std::vector<SeenLabel> kept;
  for (SeenLabel& l : labels_) (l.color == color ? taken : kept).push_back(std::move(l));
  labels_ = std::move(kept);
  return taken;
}

void Belief::RestoreLabels(std::vector<SeenLabel> taken) {
  if (taken.empty()) return;
  const std::string color = taken.front().color;
  std::erase_if(labels_, [&](const SeenLabel& l) { return l.color == color; });
  for (SeenLabel& l : taken) labels_.push_back(std::move(l));
}

void Belief::MoveLabels(const Pose2& t) {
  for (SeenLabel& l : labels_) {
    const Position2 centre = l.Center();
    const Position2 moved = t * centre;
    const Position2 p = t * Position2(l.position.x(), l.position.y());
    l.position.x() = p.x();
    l.position.y() = p.y();
    if (l.extent) {
      l.extent->min += moved - centre;
      l.extent->max += moved - centre;
    }
  }
}

std::vector<std::ptrdiff_t> MovedCellSources(const map::ElevationMap& map, const Pose2& t) {
  const Pose2 inv = t.Inverse();
  std::vector<std::ptrdiff_t> src(map.num_cells(), -1);
  for (int iy = 0; iy < map.size_y(); ++iy) {
    for (int ix = 0; ix < map.size_x(); ++ix) {
      const std::optional<map::Index> i = map.IndexAt(inv * map.CellCenter(map::Index(ix, iy)));
      if (i)
        src[map.LinearIndex(ix, iy)] = static_cast<std::ptrdiff_t>(map.LinearIndex(i->x(), i->y()));
    }
  }
  return src;
}

void Belief::MoveAll(const Pose2& t) {
  const std::vector<std::ptrdiff_t> src = MovedCellSources(map_, t);
  const map::ElevationMap old = map_;
  for (int iy = 0; iy < map_.size_y(); ++iy) {
    for (int ix = 0; ix < map_.size_x(); ++ix) {
      const std::ptrdiff_t s = src[map_.LinearIndex(ix, iy)];
      map_.at(ix, iy) =
          s < 0 ? map::kUnknown
                : old.at(static_cast<int>(s % old.size_x()), static_cast<int>(s / old.size_x()));
    }
  }
  for (const std::string& name : old.LayerNames()) {
    const std::span<const float> from = old.Layer(name);
    const std::span<float> to = map_.Layer(name);
    const float none = name == map::kCountLayer ? 0.0f : map::kUnknown;
    for (std::size_t k = 0; k < to.size(); ++k)
      to[k] = src[k] < 0 ? none : from[static_cast<std::size_t>(src[k])];
  }
  MoveLabels(t);
  for (auto& [tag, p] : pieces_)
    if (!p.carried) p.pose = t * p.pose;
  for (StructureLink& l : links_) l.pose = t * l.pose;
}

std::size_t Belief::KnownCells() const {
  std::size_t n = 0;
  for (const float h : map_.heights()) n += std::isfinite(h) ? 1 : 0;
  return n;
}

std::optional<NearSighting> Belief::Near(const std::string& color) const {
  for (const NearSighting& n : near_)
    if (n.color == color) return n;
  return std::nullopt;
}

}  // namespace rampart::planner
