/** @file
 * The simulated world: solids (boxes and wedges, upright, rotated about z only), coloured labels
 * painted on surfaces, AprilTags textured onto the faces of blocks and wedges, desks whose drawers
 * open.
 *
 * MuJoCo's split: WorldModel is what a scenario describes and never changes during a run; the
 * mutable part (where each piece is, how far each drawer is open, which piece the robot carries) is
 * WorldState. World joins them and answers the geometric queries the renderer and the physics ask:
 * ray casts and the height of the surface under a point.
 *
 * Frames: world z up, metres, radians. A solid's local frame has its origin at the centre of its
 * bottom face, x along yaw. A wedge rises along local +x: its cross-section is the right triangle
 * (-sx/2, 0), (sx/2, 0), (sx/2, sz) in local (x, z), extruded along y.
 */
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rampart/common/error.hpp"
#include "rampart/common/geometry.hpp"

namespace rampart::sim {

/** Facts from the paper (§III-B, §IV) that the physics enforces. */
namespace paper {
inline constexpr double kModuleSide_m = 0.080;   ///< SMORES-EP module: 80 mm cube
inline constexpr double kModuleMass_kg = 0.473;  ///< 473 g
inline constexpr double kBlockSide_m = 0.080;    ///< block: 80 mm cube
inline constexpr double kBlockMass_kg = 0.162;   ///< 162 g
inline constexpr double kWedgeSide_m = 0.080;    ///< wedge: right prism, two 80 mm sides
inline constexpr double kWedgeMass_kg = 0.142;   ///< 142 g
inline constexpr double kMaxBridgeLength_m =
    0.480;  ///< longer cannot carry 3 modules at its centre
inline constexpr double kMaxRampIncline_rad = 0.7853981633974483;  ///< 45 degrees
inline constexpr int kMinModulesForRamp = 3;         ///< driving up a wedge needs 3 or more modules
inline constexpr double kCommandRate_hz = 20.0;      ///< commands reach a module at about 20 Hz
inline constexpr double kDownCameraStem_m = 0.40;    ///< the downward webcam's stem
inline constexpr double kSensorBodyHeight_m = 0.07;  ///< sensor module body 90 x 70 x 70 mm
inline constexpr double kSensorBodyLength_m = 0.09;
}  // namespace paper

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

enum class Shape { kBox, kWedge };

/** What a solid is, for rules that care (pieces move; furniture does not). */
enum class SolidKind { kFurniture, kBlock, kWedge, kPlank, kDrawerPart };

/** An upright solid. */
struct Solid {
  Shape shape = Shape::kBox;
  SolidKind kind = SolidKind::kFurniture;
  Position2 center;                 ///< centre of the bottom face, world x, y
  double z_bottom_m = 0.0;          ///< world z of the bottom face
  Eigen::Vector3d size_m{0, 0, 0};  ///< extent along local x, y, z
  double yaw_rad = 0.0;
  Rgb8 color{160, 160, 160};
  /** AprilTag (tag36h11) on the top face of a block or the incline of a wedge; -1 if none. */
  int tag_id = -1;
  /** Index of the scenario object this solid belongs to. */
  int object = -1;
  /** Index into WorldState::pieces for blocks and wedges, else -1. */
  int piece = -1;
  /** Not there (yet): a fixed solid a scenario's `world_events:` sets down later starts hidden;
   * World::solids() leaves it out, so no ray, support or collision meets it until it appears. */
  bool hidden = false;

  double z_top_m() const { return z_bottom_m + size_m.z(); }
  /** Height of the top surface at world point @p p, or nullopt outside the footprint. */
  std::optional<double> TopAt(const Position2& p) const;
  /** World x, y of the footprint's four corners, counter-clockwise. */
  std::array<Position2, 4> FootprintCorners() const;
};

/** Whether the footprints (Solid::FootprintCorners) of @p a and @p b overlap once each is shrunk by
 * @p shrink_m on every side (grown where it is negative: -c/2 asks for a gap of at least c). The
 * separating-axis test of two oriented rectangles; heights are not compared. */
bool FootprintsOverlap(const Solid& a, const Solid& b, double shrink_m);

/** The robot's cluster as a solid, for what must keep out of it: the sensor module at @p pose
 * (its centre), @p modules modules in a row behind it, 70 mm high from the bottom (z_bottom_m 0:
 * the caller sets it). */
Solid RobotBody(const Pose2& pose, int modules);

/** Whether @p a and @p b overlap by more than 1 mm in height and, each footprint shrunk by 1 mm on
 * every side, more than 2 mm in footprint: what a scenario may not declare (its objects may touch).
 */
bool SolidsOverlap(const Solid& a, const Solid& b);

class World;

/** How much of a set-up move a piece can make (SetDownAlongMove). */
struct SetDown {
  double fraction = 1.0;  ///< of the move and of the turn, in [0, 1]; 1: the whole move is clear
  int overlapped = -1;    ///< a piece the whole move would overlap, -1 if none
  bool left_surface = false;  ///< on_its_surface: the whole move would leave its surface
};

/**
 * Where along a move a piece can be set down without overlapping another piece, as a person
 * setting pieces up on a table would: piece @p piece of @p world, moved from where it stands by
 * t * @p move and turned by t * @p turn_rad, for the largest t in [0, 1] at which its footprint
 * keeps at least @p clearance_m from every other piece it is that far from where it stands and
 * does not overlap (SolidsOverlap) the pieces it already stands closer to (a scenario's pieces may
 * touch: an assembled ramp). Pieces whose heights do not meet (one stacked on another, one on the
 * floor below a table) are never in the way. The fraction is the largest clear one of a grid of
 * 1/100 steps, then bisected to 1e-6, and always clear (t = 0, where it stands, is).
 *
 * With @p on_its_surface the piece is also kept on the surface it stands on, as an
 * experimenter who misplaces a piece still sets it down on its table: every corner of its
 * footprint (and its centre) over support at its own bottom's height (within 1 mm), and no
 * overlap (SolidsOverlap) with the furniture. @p overlapped is then -1 when what the whole move
 * met was the surface's edge or the furniture (SetDown::left_surface says so).
 */
SetDown SetDownAlongMove(const World& world, int piece, const Position2& move, double turn_rad,
                         double clearance_m, bool on_its_surface = false);

/** Side length of the black square of a tag textured on an 80 mm face: the 10-cell tag36h11 image
 * (with its white border) spans 70 mm, so 8 cells = 56 mm (AprilTag's "tag size"). */
inline constexpr double kTagImageSide_m = 0.070;
inline constexpr double kTagSize_m = 0.056;

/** A flat coloured rectangle painted on a surface (the pink drawer label, the pink goal zone). */
struct Label {
  std::string name;
  std::string color_name;  ///< e.g. "pink"
  Rgb8 color{255, 105, 180};
  Eigen::Vector3d center{0, 0, 0};  ///< world, on the surface
  Eigen::Vector3d normal{0, 0, 1};  ///< outward normal of the surface it is painted on
  Eigen::Vector3d axis_u{1, 0, 0};  ///< in-plane axis of the first side
  double half_u_m = 0.0;
  double half_v_m = 0.0;
  bool is_goal_zone = false;
  /** Not painted (yet): no ray sees it. A scenario's `world_events:` label that appears later
   * starts hidden (Simulator shows it then). */
  bool hidden = false;
};

/** A drawer of a desk; it slides along the desk's local +x. */
struct Drawer {
  double bottom_m = 0.0;    ///< height of the drawer's bottom above the desk's base
  double height_m = 0.0;    ///< front panel height
  double contents_m = 0.0;  ///< height of what is inside, above the drawer's bottom (0: empty)
};

/** A desk: a cabinet with drawers on its +x face. */
struct Desk {
  std::string name;
  Position2 center;
  double z_bottom_m = 0.0;
  Eigen::Vector3d size_m{0, 0, 0};
  double yaw_rad = 0.0;
  Rgb8 color{120, 120, 130};
  std::vector<Drawer> drawers;
  int object = -1;
};

/** A block, wedge or plank: movable, tagged. Blocks and wedges have the paper's 80 mm size; a plank
 * (a board of any size, for experiments beyond the paper's pieces) has its own. */
struct PieceSpec {
  std::string name;
  SolidKind kind = SolidKind::kBlock;  ///< kBlock, kWedge or kPlank
  Eigen::Vector3d size_m{0.08, 0.08, 0.08};
  int tag_id = -1;
  Rgb8 color{205, 170, 125};
  int object = -1;
};

/** Where a piece is now. */
struct PiecePose {
  Position2 center;
  double z_bottom_m = 0.0;
  double yaw_rad = 0.0;
  bool carried = false;  ///< held by the robot (it moves with the robot)
  int assembly = -1;     ///< pieces with the same id are joined by their magnets
};

/** The read-only description of a world. */
struct WorldModel {
  Rgb8 floor_color{185, 185, 180};
  std::vector<Solid> fixed;  ///< furniture, walls, boxes, tables
  std::vector<Desk> desks;
  std::vector<PieceSpec> pieces;
  std::vector<Label> labels;
  /** Initial state of the pieces (scenario positions). */
  std::vector<PiecePose> initial_pieces;
  /** Names of every object (by object index) and where the scenario declared it. */
  std::vector<std::string> object_names;
  std::vector<SourceLocation> object_where;
};

/** The mutable part of a world. */
struct WorldState {
  std::vector<PiecePose> pieces;
  std::vector<std::vector<double>> drawer_open_m;  ///< [desk][drawer] how far pulled out
};

/** A ray-cast result. */
struct RayHit {
  double t = 0.0;                   ///< distance along the (unit) ray, metres
  Eigen::Vector3d point{0, 0, 0};   ///< world
  Eigen::Vector3d normal{0, 0, 1};  ///< outward, world
  Rgb8 albedo;                      ///< surface colour before shading (tag texture, label applied)
  int solid = -1;                   ///< index into World::solids(), -1 for the floor
  int tag_id = -1;                  ///< the tag whose image the point lies on, -1 if none
  int label = -1;                   ///< index into WorldModel::labels painted there, -1 if none
};

/** A convex solid as half-spaces n . p <= d in its local frame (at most 6), with its yaw's cos/sin.
 */
struct ConvexPlanes {
  std::array<Eigen::Vector3d, 6> n;
  std::array<double, 6> d;
  int count = 0;
  double cos_yaw = 1.0, sin_yaw = 0.0;
  Eigen::Vector3d aabb_min{0, 0, 0}, aabb_max{0, 0, 0};  ///< world bounding box
};

/** Model + state + the derived list of solids. Copyable (a run's snapshot). */
class World {
 public:
  World() = default;
  explicit World(WorldModel model);

  const WorldModel& model() const { return model_; }
  const WorldState& state() const { return state_; }
  /** Changes the state; call Rebuild() after (done by the setters below). */
  WorldState& mutable_state() { return state_; }
  void Rebuild();
  /** Paints label @p index (into model().labels) or hides it (Label::hidden). */
  void SetLabelHidden(int index, bool hidden);
  /** Sets down the fixed solids of scenario object @p object (WorldModel::fixed) or takes them
   * away (Solid::hidden), and rebuilds. */
  void SetObjectHidden(int object, bool hidden);

  /** Every solid now: fixed ones (but hidden ones), desks and their drawers, and the pieces. */
  const std::vector<Solid>& solids() const { return solids_; }

  /** Nearest hit of the ray origin + t * dir (dir unit) with t in (t_min, t_max]; the floor is z =
   * 0. Solids of piece @p skip_piece are ignored (-1: none). Of solids hit at the same t the one
   * of lowest index wins, and the floor wins a tie with a solid. For many rays from one origin use
   * RayCaster (the same results, bit for bit, with the per-origin work done once). */
  std::optional<RayHit> Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                             double t_min, double t_max, int skip_piece = -1) const;

  /** The reference implementation of Cast(): every solid's bounding box, then its half-spaces, and
   * the hit's albedo and label computed as the first renderer did. Slow; kept so that tests can
   * check that Cast() and RayCaster give bit-identical hits (tests/sim/fast_render_test.cpp). */
  std::optional<RayHit> CastBruteForce(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                       double t_min, double t_max, int skip_piece = -1) const;

  /**
   * Height of the highest top surface over @p p (0 for the bare floor), ignoring the pieces of
   * assembly
   * @p skip_assembly and carried pieces. This is the 2.5D ground truth the map is compared with.
   */
  double SurfaceHeight(const Position2& p, int skip_assembly = -1) const;
  /** Highest top surface over @p p that is at most @p below_z_m (what something at that height
   * would rest on), ignoring carried pieces and the pieces of @p skip_assembly. */
  double SupportBelow(const Position2& p, double below_z_m, int skip_assembly = -1) const;

  /** Index of the piece whose tag is @p tag_id, or -1. */
  int PieceWithTag(int tag_id) const;

  /** The tag36h11 bit of cell (col, row) of tag @p id's 10 x 10 image: true for white. */
  static bool TagCellIsWhite(int id, int col, int row);

 private:
  friend class RayCaster;

  /** The hit record of the nearest surface found by a cast: floor, or solid @p solid's plane. */
  RayHit MakeHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t, bool floor,
                 int solid, int plane) const;
  Rgb8 Albedo(int solid, const Eigen::Vector3d& p_world, const Eigen::Vector3d& n_local,
              int* tag) const;
  int LabelAt(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const;

  WorldModel model_;
  WorldState state_;
  std::vector<Solid> solids_;
  std::vector<ConvexPlanes> planes_;
  /** Per label: normal x axis_u, the second in-plane axis (labels never move). */
  std::vector<Eigen::Vector3d> label_v_;
};

/**
 * Many rays from one origin (a camera's centre) against a World, as World::Cast() casts them but
 * faster, with bit-identical results: what depends only on the origin (each solid's origin in its
 * local frame and each half-space's offset d_i - n_i . o) is computed once, and a ray tests only
 * candidate solids, e.g. those whose bounding box meets the cone of an image tile's rays
 * (SolidsInCone). Culling is conservative (a solid is left out only when a plane separates it from
 * the cone with 1 um to spare), and the candidates are tested in index order with
 * the same arithmetic as World::CastBruteForce, so the nearest hit, its ties and every bit of the
 * hit record are the same.
 *
 * The World must outlive the caster and must not change (Rebuild) while it is used.
 */
/** What every ray of a cone hits (RayCaster::UniformInCone): one face of a solid (-1: the
 * floor), one cell of a tag image or none, and the label painted there (-1: none). */
struct UniformSurface {
  int solid = -1;
  int plane = -1;  ///< the face: index into the solid's half-spaces (-1: the floor)
  int tag = -1;    ///< the tag whose image is there, -1 if none
  int label = -1;
};

class RayCaster {
 public:
  RayCaster(const World& world, const Eigen::Vector3d& origin);

  const Eigen::Vector3d& origin() const { return origin_; }

  /**
   * Indices (ascending) of the solids whose bounding box may meet a ray from origin() whose
   * direction lies in the convex cone spanned by @p edges (four directions in order around the
   * cone, e.g. an image tile's corner rays, spanning less than a half-space). Any solid a ray of
   * the cone can hit is in @p out. A solid is left out when its bounding box is at least 1 um
   * outside one side of the cone or, for a cone of downward rays, when one of its box's side faces
   * has the cone's part between the box's bottom and top heights at least 1 um outside it.
   */
  void SolidsInCone(const std::array<Eigen::Vector3d, 4>& edges, std::vector<int>* out) const;

  /**
   * Whether every ray from origin() with a direction in the cone of @p edges (as for
   * SolidsInCone) and t in (t_min, t_max] provably hits the same surface with the same albedo and
   * normal: one face of a solid of @p candidates (the cone's SolidsInCone) or the floor, in the
   * same cell of a tag image or in none, inside the same label or none, with every other
   * candidate's box missed before that surface. Proven with a 1 um margin on the cone's four
   * edges (the cone is convex, and so are a face, a tag cell, a label's region and the cone's
   * part before the surface), so a result means World::Cast of any such ray returns that
   * surface's albedo and normal, that tag and that label; nullopt means "not proven" (each ray
   * must be cast). Used by Render to colour such image cells from one ray.
   */
  std::optional<UniformSurface> UniformInCone(const std::array<Eigen::Vector3d, 4>& edges,
                                              std::span<const int> candidates, double t_min,
                                              double t_max) const;

  /** The t at which World::Cast(origin(), @p dir, …) meets @p surface, computed as Cast
   * computes it (the same bits), for a ray of a cone UniformInCone returned @p surface for. */
  double SurfaceT(const UniformSurface& surface, const Eigen::Vector3d& dir) const;

  /** World::Cast(origin(), dir, …) over the solids @p candidates only (ascending indices). */
  std::optional<RayHit> Cast(std::span<const int> candidates, const Eigen::Vector3d& dir,
                             double t_min, double t_max, int skip_piece = -1) const;
  /** World::Cast(origin(), dir, …) over every solid. */
  std::optional<RayHit> Cast(const Eigen::Vector3d& dir, double t_min, double t_max,
                             int skip_piece = -1) const;

 private:
  /** Whether no ray of the cone of @p edges (all pointing down) meets the bounding box of solid
   * @p i between world heights @p z_lo and @p z_hi: a face plane of the box (in its frame) has the
   * cone's part between those heights at least 1 um outside it. */
  bool ConeMissesBox(const std::array<Eigen::Vector3d, 4>& edges, int i, double z_lo,
                     double z_hi) const;
  /** Whether the convex hull of origin() and the four points @p q (where the cone's edges meet a
   * surface) is at least 1 um outside a face plane of the bounding box of solid @p i. */
  bool PyramidMissesBox(int i, const std::array<Eigen::Vector3d, 4>& q) const;

  const World* world_;
  Eigen::Vector3d origin_;
  std::vector<int> all_;                       ///< 0 … n-1
  std::vector<Eigen::Vector3d> o_local_;       ///< origin in each solid's local frame
  std::vector<std::array<double, 6>> offset_;  ///< per solid, d_i - n_i . o_local
};

}  // namespace rampart::sim
