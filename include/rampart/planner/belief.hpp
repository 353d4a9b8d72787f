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

#include <cstddef>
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
  /** Not seen: a block of the robot's whose tag no frame has shown, inferred under a wedge that
   * rests a block's height above the ground (its top face, and tag, covered by the wedge). */
  bool inferred = false;
};

/** An axis-aligned box on the ground plane of the world (estimate) frame, metres. */
struct Extent2 {
  Position2 min{0, 0}, max{0, 0};
  Position2 Center() const { return 0.5 * (min + max); }
  Position2 Size() const { return max - min; }
};

/** A coloured label the robot has seen (the pink drawer label, the pink goal zone). */
struct SeenLabel {
  std::string color;
  Eigen::Vector3d position{0, 0, 0};  ///< world, estimate (mean of sightings)
  int sightings = 0;
  double seen_s = 0.0;
  /**
   * The label's extent on the ground plane: the pixels of its blob back-projected through their
   * depth, from the sightings in which the whole blob was seen (not cut by the image border nor
   * by the camera's minimum range), averaged with weights 1/sigma(z)^2 of the blob's median depth
   * so that nearer sightings count more. nullopt until one complete sighting. For a pink zone on
   * a surface seen at a grazing angle the blob's median-depth position lies toward the near edge
   * (perspective puts most pixels there); the extent's centre does not.
   */
  std::optional<Extent2> extent;
  double extent_weight = 0.0;  ///< the sum of the weights of the sightings in extent
  /** The best estimate of the label's centre on the ground plane: the extent's centre when
   * known, else the mean sighting position. */
  Position2 Center() const { return extent ? extent->Center() : Position2(position.head<2>()); }
};

/** A coloured blob a front frame showed with no depth at all: every pixel nearer than the
 * camera's minimum range (0.6 m), so it is no SeenLabel. Its centroid's ray is cast onto the plane
 * of the robot's own ground (a zone painted on the surface the robot stands on lies there; for
 * anything else the point is only a direction to look in). */
struct NearSighting {
  std::string color;
  Position2 position{0, 0};  ///< on the robot's ground plane, world (estimate)
  double seen_s = 0.0;
};

/**
 * The goal test of "visit ZONE" (paper §V-B: the robot reaches the pink goal zone): the point @p p
 * (the robot's pose estimate) lies inside the zone's perceived extent shrunk by @p margin_m on
 * every side. A label without a perceived extent is never reached. A margin larger than half the
 * extent leaves nothing inside.
 */
bool InsideZone(const SeenLabel& zone, const Position2& p, double margin_m);

/** What perception settings the belief uses. */
struct BeliefOptions {
  double resolution_m = 0.02;
  Position2 map_min{-3.0, -3.0};  ///< relative to the start pose's position
  Position2 map_max{3.0, 3.0};
  int min_blob_px = 12;
  /** The colour classes (perception::ColorClassNamed) whose blobs are labels; the mission's are
   * pink and those its bindings name. */
  std::vector<std::string> label_colors{"pink"};
  int min_label_sightings = 2;  ///< a label counts as seen after this many frames saw it
  /** Fraction of a blob's pixels that may lack depth for the sighting to count as complete. */
  double max_missing_depth_fraction = 0.02;
  int fusion_stride = 2;
  /** Radius of the disc under the robot marked as known ground at its own height, metres. It
   * reaches past the robot's front (45 mm ahead of the pose): at an edge the robot stopped at,
   * the cells it felt to be a drop are forgotten again on the executor's working map
   * (ForgetFeltDrops). */
  double footprint_radius_m = 0.10;
  /** Registration check (recovery): a front frame whose depth disagrees with the map where both
   * are known (FrameAgreement) beyond what the sensor's noise explains is not fused. Off: every
   * frame is fused. */
  bool check_registration = false;
  /** A cell disagrees when the frame's height is this far from the map's (5 cm: beyond the depth
   * noise at the camera's 3 m range and a cell's edge effects, within a 2 deg pitch error at
   * 1.5 m). */
  double registration_tolerance_m = 0.05;
  /** A frame is rejected when more than this share of the cells it shares with the map
   * disagree, out of at least registration_min_overlap cells. */
  double registration_max_disagreement = 0.08;
  std::size_t registration_min_overlap = 150;
  /** After this many frames rejected in a row the next is fused anyway: the map, not the frame,
   * is then what is out of date (a drifted estimate, a changed world). */
  int registration_max_rejections = 3;
};

/** A structure placed across a feature (paper §III-C: augmenting changes the environment the
 * next action is resolved in): the two regions the feature separated are joined, and the way
 * from one to the other is over the structure, an environment of its kind and size. */
struct StructureLink {
  std::string structure;  ///< the design's name (bridge-160, ramp-2)
  std::string kind;       ///< "bridge" or "ramp": the environment of the way over it
  std::string parameter;  ///< "length_m" (bridge) or "incline_deg" (ramp)
  double size = 0;        ///< the value of parameter
  /** The structure's frame as last seen (world, estimate): x from the region it is entered from
   * to the region it leads to. */
  Pose2 pose;
  double near_z_m = 0;  ///< the ground its near end stands on (world, estimate)
  bool used = false;    ///< crossed or climbed
};

/** How a depth frame agrees with a map (the registration check of Belief::Observe). */
struct FrameAgreement {
  std::size_t overlap = 0;   ///< cells the frame measures that the map already knows well
  std::size_t disagree = 0;  ///< of those, cells whose heights differ by more than the tolerance
  double Share() const { return overlap == 0 ? 0.0 : static_cast<double>(disagree) / overlap; }
};

/** Compares @p frame, back-projected through its estimated pose (every @p stride-th pixel, the
 * highest point per cell as perception::ElevationFusion takes it), with the cells of @p map that
 * hold a height fused from two or more measurements (map::kCountLayer): a cell disagrees when the
 * two heights differ by more than @p tolerance_m. A frame taken from a wrong camera pose (paper
 * §V: a pose error of the SLAM) shifts or tilts the whole surface it sees, so many cells at edges
 * and far away disagree; a frame of a world that changed locally (a piece placed) disagrees in a
 * few cells. */
FrameAgreement CompareFrameWithMap(const map::ElevationMap& map, const RgbdFrame& frame, int stride,
                                   double tolerance_m);

/** For each cell of @p map (by linear index), the linear index of the cell whose contents are
 * there once everything the map holds moves by @p t (world, estimate: a point p goes to t * p):
 * the cell holding t^-1 of its centre, or -1 when that falls off the map. */
std::vector<std::ptrdiff_t> MovedCellSources(const map::ElevationMap& map, const Pose2& t);

/**
 * The extent, on the plane z = @p plane_z_m (world, estimate), of the largest blob of @p cls in
 * the downward frame @p f, when that blob is seen whole (not touching the image border) and has
 * at least @p min_px pixels: each pixel's four corners cast through the frame's estimated camera
 * pose onto the plane, the extreme 1 % on each side dropped (a mis-classified pixel at the rim).
 * The downward camera looks straight down from its 40 cm stem at the 1 m x 0.75 m before the
 * robot, so a zone painted on the surface the robot stands on is measured there to millimetres,
 * in the estimate the robot has now (recovery `confirm_zone`). nullopt otherwise.
 */
std::optional<Extent2> ZoneInDownFrame(const DownFrame& f, const perception::ColorClass& cls,
                                       double plane_z_m, int min_px = 200);

/**
 * The belief: updated from frames (Observe), queried by the executor. Not thread-safe.
 */
class Belief {
 public:
  Belief(const Pose2& start, const std::map<int, PieceKind>& known_tags,
         BeliefOptions options = {});

  /** Captures and fuses a front and a down frame at the robot's current estimate. */
  void Observe(SensorInterface& sensors, const PoseEstimate& estimate);
  /** From now on every front frame Observe uses (the map, its registration check, the labels)
   * has its camera pose corrected for a camera that maps surfaces @p bias_m further along its
   * optical axis than they are (CorrectAlongOpticalAxis): the bias recalibrate_camera learnt
   * (paper §VI, features located not accurately enough). nullopt: frames as reported. Cells
   * fused before stay as they were (the near edge there is where the wheels felt it). */
  void SetFrontCameraAxisBias(std::optional<double> bias_m) { front_axis_bias_m_ = bias_m; }
  std::optional<double> front_camera_axis_bias() const { return front_axis_bias_m_; }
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
  /** Front frames not fused because they disagreed with the map (check_registration). */
  int rejected_frames() const { return rejected_frames_; }
  /** The agreement of the last front frame with the map before it was fused (or rejected). */
  const FrameAgreement& last_agreement() const { return last_agreement_; }
  /** Adds, for each seen wedge resting a block's height above @p ground_z with no seen block
   * under it, one of the robot's blocks no frame has shown (SeenPiece::inferred). */
  void InferHiddenBlocks(double ground_z);
  /** Moves each inferred block (SeenPiece::inferred) under the wedge it was inferred under as
   * that wedge is seen now: the seen wedge resting a block's height above @p ground_z nearest
   * the block, within @p max_m of it. An inferred block otherwise keeps the pose of the sighting
   * it was inferred from, while the wedge's is updated by later frames (minutes apart, with the
   * estimate's drift between: the block and its wedge then seemed 5-14 cm apart). @returns the
   * number of blocks moved. */
  int FollowHiddenBlocks(double ground_z, double max_m = 0.25);
  /** Removes every label of @p color and @returns them: a re-sighting then starts afresh (the
   * pose estimate may have drifted since they were seen, and an average with those sightings
   * would keep part of the drift). RestoreLabels puts them back when the fresh look fails. */
  std::vector<SeenLabel> TakeLabels(const std::string& color);
  /** Puts @p taken (from TakeLabels) back in place of the labels of their colour seen since. */
  void RestoreLabels(std::vector<SeenLabel> taken);
  /** Moves every label by @p t (world, estimate: a point p goes to t * p; an extent keeps its
   * size and moves with its centre): the labels as they would be seen now after the estimate
   * drifted by t^-1 since they were seen (relook_gap measures that drift on the gap's edges). */
  void MoveLabels(const Pose2& t);
  /** Moves the map (every layer, MovedCellSources; cells from off the map become unknown), the
   * labels (MoveLabels), the pieces not carried and the structures placed (links) by @p t: what
   * was fused before the estimate drifted by t^-1, as it would be seen now (recovery
   * `far_label`: a drift of 50 cm and 30 deg left the drawers of the map where the relocalized
   * ledge's stance is). */
  void MoveAll(const Pose2& t);
  /** The downward frame the last Observe captured (nullopt before the first). */
  const std::optional<DownFrame>& last_down() const { return last_down_; }
  /** Map cells known now (for "the map changed"). */
  std::size_t KnownCells() const;
  /** Where the front camera was (world, estimate) for the last front frame Observe used. */
  const std::optional<Eigen::Vector3d>& last_front_origin() const { return last_front_origin_; }
  /** The last blob of @p color seen with no depth (NearSighting), if any frame showed one. */
  std::optional<NearSighting> Near(const std::string& color) const;
  /** Joins the two regions @p link's structure spans (see StructureLink). */
  void JoinRegions(StructureLink link) { links_.push_back(std::move(link)); }
  /** Every structure placed, in the order placed. */
  const std::vector<StructureLink>& links() const { return links_; }
  std::vector<StructureLink>& mutable_links() { return links_; }

 private:
  BeliefOptions options_;
  map::ElevationMap map_;
  perception::ElevationFusion fusion_;
  perception::TagDetector tags_;
  std::map<int, PieceKind> known_tags_;
  std::map<int, SeenPiece> pieces_;
  std::vector<SeenLabel> labels_;
  int frames_ = 0;
  int rejected_frames_ = 0;
  int rejected_in_a_row_ = 0;
  FrameAgreement last_agreement_;
  std::optional<double> front_axis_bias_m_;           ///< SetFrontCameraAxisBias
  std::optional<DownFrame> last_down_;                ///< last_down
  std::vector<NearSighting> near_;                    ///< Near: the last of each colour
  std::optional<Eigen::Vector3d> last_front_origin_;  ///< last_front_origin
  std::vector<StructureLink> links_;                  ///< JoinRegions
};

}  // namespace rampart::planner
