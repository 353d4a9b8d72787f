/** @file
 * Navigation on the robot's own map (paper §III-C: the planner drives within traversable regions;
 * §IV: the robot moves on the map it builds). A grid A* over the cells of the robot's belief map:
 * known cells level with the ground the robot stands on are free, unknown cells may be crossed at a
 * higher cost (the robot explores optimistically; the simulator, like the real robot, stops at an
 * edge it would drive over), everything else is an obstacle inflated by the robot's radius.
 */
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rampart/common/geometry.hpp"
#include "rampart/map/elevation_map.hpp"

namespace rampart::planner {

struct NavigationOptions {
  double level_tolerance_m = 0.015;  ///< a known cell within this of the ground height is free
  double robot_radius_m = 0.08;      ///< obstacles are inflated by this
  double unknown_cost = 4.0;         ///< cost of an unknown cell relative to a known free one
  bool allow_unknown = true;
  /** Inpainting: an unknown cell whose known neighbours within this radius are level fills in. */
  double inpaint_radius_m = 0.05;
  double inpaint_flatness_m = 0.01;
};

/** Cell classes of a navigation grid. */
enum class NavCell : std::uint8_t { kFree, kUnknown, kBlocked };

/** A grid for planning at ground height @p ground_z. Cells listed in @p blocked (linear indices)
 * are obstacles whatever the map says (edges felt, pieces seen). */
struct NavGrid {
  int size_x = 0, size_y = 0;
  double resolution_m = 0.02;
  Position2 origin{0, 0};
  std::vector<NavCell> cells;
  NavCell At(int ix, int iy) const { return cells[static_cast<std::size_t>(iy) * size_x + ix]; }
  /** The cell holding world point @p p: floor((p - origin) / resolution) per axis (the one
   * conversion of world to cell the planner uses); it may lie outside the grid (Inside). */
  map::Index CellOf(const Position2& p) const {
    return map::Index(static_cast<int>(std::floor((p.x() - origin.x()) / resolution_m)),
                      static_cast<int>(std::floor((p.y() - origin.y()) / resolution_m)));
  }
  /** The world point at the centre of cell (@p ix, @p iy). */
  Position2 CenterOf(int ix, int iy) const {
    return Position2(origin.x() + (ix + 0.5) * resolution_m,
                     origin.y() + (iy + 0.5) * resolution_m);
  }
  bool Inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < size_x && iy < size_y; }
};

/** Fills small holes of @p map (grid_map's inpainting, restricted to level neighbourhoods). */
map::ElevationMap Inpaint(const map::ElevationMap& map, double radius_m, double flatness_m);

/** Marks the cells of @p map the robot felt to be a drop (@p felt == 1 at a cell's linear index;
 * 2, a step up, and 0 are left) unknown again: the footprint the belief marks as ground while the
 * robot stood and turned at an edge reaches past the robot's front, over the drop; left there,
 * it narrows a gap on the map (and inpainting may then close it, joining two tables into one
 * region). The camera never sees the cells right in front of the robot (0.6 m minimum range), so
 * what the robot felt there is all it knows. @p felt must have one entry per cell of @p map. */
void ForgetFeltDrops(map::ElevationMap& map, const std::vector<std::uint8_t>& felt);

/** A loose piece as the map sees it: its centre and the height of its bottom face (world). */
struct LyingPiece {
  Position2 center{0, 0};
  double base_z_m = 0;
};

/**
 * Lowers to its base every cell of @p map within @p radius_m of a lying piece's centre that stands
 * more than @p clearance_m above that base: the piece itself, not the ground. The robot's own
 * building material is no part of the terrain it must cross (it carries the pieces away), yet an
 * 80 mm piece reads as a wall on the map, and a row of them splits a table into regions that no
 * feature links. Cells at or below the base (a table's edge the disc overlaps, a gap beyond it) and
 * unknown cells are left as they are: a surface is never raised nor extended past its edge.
 */
void LevelLyingPieces(map::ElevationMap& map, const std::vector<LyingPiece>& pieces,
                      double radius_m, double clearance_m);

NavGrid BuildNavGrid(const map::ElevationMap& map, double ground_z,
                     const std::vector<std::uint8_t>& blocked, const NavigationOptions& options);

/**
 * A* from @p start to the cell nearest @p goal that is not blocked, within @p goal_tolerance_m of
 * it. 8-connected, octile heuristic. The start cell and its surroundings are always free (the robot
 * stands there). @returns simplified waypoints (line of sight over non-blocked cells), ending at
 * the reached cell; nullopt when no path exists.
 */
std::optional<std::vector<Position2>> PlanPath(const NavGrid& grid, const Position2& start,
                                               const Position2& goal, double goal_tolerance_m,
                                               double unknown_cost, double* cost = nullptr);

/**
 * The centre of the free cell of @p g nearest @p from that lies at least @p min_m and at most
 * @p max_m from it (metres, world frame), for a robot whose own cell the inflated obstacles around
 * it leave no way out of (at a table's edge, beside a piece): the planner clears only 6 cm round
 * its start (PlanPath). @returns nullopt when no free cell lies in that ring.
 */
std::optional<Position2> NearestFreeCell(const NavGrid& g, const Position2& from, double min_m,
                                         double max_m);

// --- geometry of what the robot builds (the executor's placing and recovery) ------------------

/**
 * Slope dx/dl of a straight edge crossed by lines at lateral offsets @p lateral_m (sorted
 * ascending) at positions @p along_m along them: a least-squares line, refitted up to three times
 * without the points more than 1.5 cm off it (a hole in a fused map makes an edge look farther).
 * @returns nullopt when fewer than 6 points spanning 10 cm remain, or the fit's RMS residual
 * stays above 8 mm (not a straight edge).
 */
std::optional<double> FitEdgeSlope(std::vector<double> lateral_m, std::vector<double> along_m);

/** A piece of a structure as placed: its slot in the structure's frame and where it was seen
 * (any common frame). A block is square: its seen heading is known only modulo a quarter turn. */
struct SlotSighting {
  Pose2 slot;
  Pose2 seen;
  bool quarter_turn_symmetric = false;
};

/**
 * The frame F of a structure as it lies: F * slot ≈ seen over @p pieces, in the least-squares
 * sense. Its rotation is the mean of the rotation that best maps the slots' centres onto the
 * pieces' (2-D Kabsch, used when the slots spread 2 cm or more from their centroid) and of the
 * pieces' headings less their slots' (blocks' reduced to the quarter turn nearest the first
 * estimate); its translation maps the slots' centroid onto the pieces'.
 * @returns nullopt for no pieces.
 */
std::optional<Pose2> FitStructureFrame(const std::vector<SlotSighting>& pieces);

/**
 * Where a piece goes to abut a neighbour seen at @p neighbour_seen: @p relative is the piece's
 * slot in the neighbour's slot frame (from the design), its translation lengthened by @p spare_m
 * (a gap the magnets close) when it is a side neighbour (more than 4 cm away). A square
 * neighbour's seen heading is first turned to the quarter turn nearest @p neighbour_expected_yaw
 * (its slot's heading in the world). A square piece (@p piece_square) is then sent in the
 * quarter turn nearest the neighbour's heading, unless @p as_designed: an arm error fixed in the
 * gripper's frame (mis-calibrated encoders) then moves both pieces alike and keeps them abutting.
 */
Pose2 AbuttingTarget(const Pose2& neighbour_seen, bool neighbour_square,
                     double neighbour_expected_yaw, const Pose2& relative, bool piece_square,
                     bool as_designed = false, double spare_m = 0.003);

/** A piece already placed, as sighted before the robot left to fetch the next one and as seen
 * again from the placing stance (both in the pose estimate of their time). */
struct AnchorSighting {
  Pose2 before;
  Pose2 now;
  bool quarter_turn_symmetric = false;  ///< a block: its heading counts modulo a quarter turn
};

/**
 * The target a piece is released at, from the placing stance: @p planned, computed from sightings
 * taken before the robot drove away to fetch the piece, moved as the placed piece of @p anchors
 * nearest to it moved between its two sightings. The pieces placed do not move, so what moved is
 * the pose estimate: its drift over the fetch round trip (odometry random walk and scale error,
 * 2-4 cm over minutes) puts the planned target off its neighbour, as the arm (working in the
 * present estimate) reaches it, by as much as the magnets' 2 cm pull; a sighting from the stance
 * shares the release's estimate, leaving the arm's 4 mm and the camera's few millimetres. A move
 * of more than @p max_move_m is no drift (a piece pulled along, a confused tag): @p planned is
 * kept, as it is without anchors.
 */
Pose2 ReleaseTarget(const Pose2& planned, const std::vector<AnchorSighting>& anchors,
                    double max_move_m);

/**
 * The estimate's drift that every placed piece of @p anchors shows alike: the rigid motion taking
 * the earlier estimate to the present one (world points x seen then at p, now at motion * p),
 * taken from the anchor nearest @p at, when two or more anchors are given and each one's own
 * motion puts @p at within @p agree_m of where the nearest one's does (a block's heading counted
 * in the quarter turn nearest its earlier one). The placed pieces stand still, so motions that
 * agree over two tags seen apart are the estimate's, whatever their size: a heading error of
 * 10 degrees (a turn's scale error over a few look-arounds) moves pieces 2 m from the
 * estimate's origin by 30 cm, where one tag seen far off may be another sighting (a piece pulled
 * along). A piece moved with another (joined and dragged) moves them alike too; the other pieces
 * seen then disagree. @returns nullopt with fewer than two anchors or when any disagrees.
 */
std::optional<Pose2> AgreedDrift(const Pose2& at, const std::vector<AnchorSighting>& anchors,
                                 double agree_m);

/**
 * How far along @p ray's x (from its origin) the first known cell of @p map within 3 cm of
 * @p top_z (a ledge's top) lies, marching a quarter cell at a time while under @p max_m. The one
 * ray march of FitLedgeEdge, the planner's ledge axis and its room-on-top test.
 * @returns nullopt when the ray leaves the map first or meets no such cell.
 */
std::optional<double> FirstTopAlong(const map::ElevationMap& map, const Pose2& ray, double top_z,
                                    double max_m);

/**
 * Whether a piece seen at @p seen stands where @p flush says it abuts its neighbour (@p flush:
 * AbuttingTarget against the neighbour as re-perceived after the placement, with no spare), within
 * @p tol_m and @p tol_rad; a square piece's (@p piece_square) heading counts modulo a quarter
 * turn. Magnets pull a piece set down within 2 cm of flush against its neighbour and square it to
 * it (§III-B): what is left between @p seen and @p flush is the two sightings' error, whatever
 * target the piece was sent to.
 */
bool AbutsFlush(const Pose2& seen, const Pose2& flush, bool piece_square, double tol_m,
                double tol_rad);

/**
 * Whether the magnets could have joined a piece seen at @p seen to a neighbour believed at
 * @p neighbour, side by side @p flush_m apart (their slots' distance): they pull a piece set down
 * with its centre at most @p reach_m farther than that from the neighbour's and its heading within
 * @p max_rad of the neighbour's, modulo a quarter turn (§III-B; 2 cm and 10°), flush and square
 * to it. A piece seen nearer than flush went toward its neighbour (it cannot lie over it: the
 * neighbour's belief is off by the arm's error) and counts as within the pull. Recovery
 * `look_behind`: a piece set against a neighbour no frame showed after its placement (believed
 * where the arm sent it), seen outside that pull, leaves the joint in doubt.
 */
bool WithinMagnetsPull(const Pose2& seen, const Pose2& neighbour, double flush_m, double reach_m,
                       double max_rad);

/**
 * The edge of a ledge whose top lies at @p top_z on @p map, near the feature pose @p at (x along
 * the climb, toward the top): parallel rays at lateral offsets -12..+12 cm (2 cm apart) start
 * @p back_m before @p at and march along its x (a quarter cell at a time, up to 2 @p back_m) to
 * the first known cell within 3 cm of the top; a least-squares line through those crossings
 * (at least @p min_rays of the 13 rays must meet the top: not at a corner) gives the edge's
 * direction, and the ray along the turned axis through the line's middle its position (the first
 * high cell's near side, half a cell in from its centre, as ChooseFor places a ledge's origin).
 * @returns the pose on the edge, x square to it toward the top; nullopt when too few rays meet
 * the top or the central ray does not.
 */
std::optional<Pose2> FitLedgeEdge(const map::ElevationMap& map, const Pose2& at, double top_z,
                                  double back_m = 0.25, int min_rays = 9);

/**
 * Where to assemble a structure whose pieces lie at @p slots (centres in the structure's frame,
 * x from the robot's side toward the feature) before carrying it to the feature at @p feature:
 * the structure's middle 0.24-0.64 m behind the feature and up to 0.3 m to its side, the site
 * turned by 0, ±45° or ±90° from the feature's axis (it is carried afterwards, so it need not
 * face the feature). A site fits when no piece and no stance of its plan (each piece's placing
 * stance @p stance_m behind it along the site's x, and the stance behind the nearest slot) lies
 * on a blocked cell of @p grid (built from @p map) or off the map; of those it takes the one with
 * the fewest unknown cells, then nearest 0.4 m straight behind the feature (the authors' mission
 * code drove to a point 0.4 m behind it). @returns nullopt with @p why (naming @p name and how
 * the candidates failed) when none fits.
 */
std::optional<Pose2> ChooseAssemblySite(const map::ElevationMap& map, const NavGrid& grid,
                                        const std::vector<Position2>& slots, double length_m,
                                        const Pose2& feature, double stance_m,
                                        const std::string& name, std::string* why);

}  // namespace rampart::planner
