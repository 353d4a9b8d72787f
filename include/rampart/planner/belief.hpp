/** @file
 * The robot's belief about its world (paper §IV: the sensor module's RGB-D camera builds the map,
 * CMVision finds the coloured labels, the downward camera tracks AprilTags on the augmentation
 * modules): its own fused elevation map, the coloured labels it has seen, the tagged pieces it has
 * seen and where, and the regions and features of its latest characterization (§III-A).
 *
 * Everything here comes from sensor frames and the robot's pose estimate, never from a world's
 * ground truth. The only prior knowledge is what a robot owner knows of the hardware: which
 * AprilTag id is on which kind of piece (block or wedge).
 */
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rampart/characterize/search.hpp"
#include "rampart/map/elevation_map.hpp"
#include "rampart/perception/color_blobs.hpp"
#include "rampart/perception/elevation_fusion.hpp"
#include "rampart/perception/tag_detector.hpp"
#include "rampart/planner/robot_interface.hpp"
#include "rampart/planner/sensor_interface.hpp"
#include "rampart/terrain/regions.hpp"

namespace rampart::planner {

/** Kinds of augmentation modules (paper §II-B). */
enum class PieceKind { kBlock, kWedge };
const char* PieceKindName(PieceKind kind);

/** A tagged piece the robot has seen. */
struct SeenPiece {
  int tag_id = -1;
  PieceKind kind = PieceKind::kBlock;
  Pose2 pose;            ///< centre of the piece, +x along which a wedge rises (world, estimate)
  double z_top_m = 0.0;  ///< height of the tag (top of a block, middle of a wedge's incline)
  double seen_s = 0.0;   ///< when last seen
  int sightings = 0;     ///< detections fused
  bool carried = false;  ///< the robot holds it
  bool used = false;     ///< part of a placed structure
};

/** A coloured label the robot has seen (the pink drawer label, the pink goal zone). */
struct SeenLabel {
  std::string color;
  Eigen::Vector3d position{0, 0, 0};  ///< world, estimate (mean of sightings)
  int sightings = 0;
  double seen_s = 0.0;
};

/** What perception settings the belief uses. */
struct BeliefOptions {
  double resolution_m = 0.02;
  Position2 map_min{-3.0, -3.0};  ///< relative to the start pose's position
  Position2 map_max{3.0, 3.0};
  int min_blob_px = 12;
  int min_label_sightings = 2;  ///< a label counts as seen after this many frames saw it
  int fusion_stride = 2;
  /** Radius of the disc under the robot marked as known ground at its own height, metres. */
  double footprint_radius_m = 0.10;
};

/**
 * The belief: updated from frames (Observe), queried by the executor. Not thread-safe.
 */
class Belief {
 public:
  Belief(const Pose2& start, const std::map<int, PieceKind>& known_tags,
         BeliefOptions options = {});

  /** Captures and fuses a front and a down frame at the robot's current estimate. */
  void Observe(SensorInterface& sensors, const PoseEstimate& estimate);
  /** Marks the cells under the robot as known ground at its height (it is standing there). */
  void MarkFootprint(const PoseEstimate& estimate);

  const map::ElevationMap& map() const { return map_; }
  map::ElevationMap& mutable_map() { return map_; }
  const std::map<int, SeenPiece>& pieces() const { return pieces_; }
  std::map<int, SeenPiece>& mutable_pieces() { return pieces_; }
  const std::map<int, PieceKind>& known_tags() const { return known_tags_; }
  /** The label of @p color seen at least min_label_sightings times, if any. */
  std::optional<SeenLabel> Label(const std::string& color) const;
  int frames() const { return frames_; }
  /** Map cells known now (for "the map changed"). */
  std::size_t KnownCells() const;

 private:
  BeliefOptions options_;
  map::ElevationMap map_;
  perception::ElevationFusion fusion_;
  perception::TagDetector tags_;
  std::map<int, PieceKind> known_tags_;
  std::map<int, SeenPiece> pieces_;
  std::vector<SeenLabel> labels_;
  int frames_ = 0;
};

}  // namespace rampart::planner
