/** @file
 * Where a platform's ledge is climbed (no landmark: a platform's side, not a drawer): pure
 * functions of the robot's own map, tested without a simulator.
 */
#pragma once

#include <optional>

#include "rampart/common/geometry.hpp"
#include "rampart/map/elevation_map.hpp"

namespace rampart::planner::internal {

/** Whether the top of a ledge whose edge lies at @p edge (x toward the top, at @p top_z on
 * @p m) continues @p room_m to each side of it as one straight edge: rays every 5 cm up to
 * @p room_m beside the edge's origin, from 0.25 m before it, meet a known cell within 3 cm of
 * the top within 4 cm of where the central ray does (FitLedgeEdge's test). A corner fails (the
 * rays past it meet nothing, or the other face far off), and so does a second platform of the
 * same height beyond a gap whose edge is in line (the rays across the gap meet nothing). The
 * first 0.4 m of the top beyond the edge must show nothing standing 4 cm above it within 10 cm
 * of the axis (a piece lying there stops the climb as a ledge of its height). */
bool RoomOnTop(const map::ElevationMap& m, const Pose2& edge, double top_z, double room_m);

/** The point a platform's ledge is climbed at: from the best match @p pose (x toward the top),
 * slid along its edge by @p lateral_m (toward the goal) back to the match itself in steps of at
 * most @p step_m, the first point whose fitted edge (FitLedgeEdge at @p top_z) has RoomOnTop
 * (@p room_m). @returns that edge, else the first fitted one (its corner nearest the goal), else
 * nullopt (no edge fitted at any step). @p roomy, when given, tells which. */
std::optional<Pose2> LedgeClimbPoint(const map::ElevationMap& m, const Pose2& pose,
                                     double lateral_m, double top_z, double step_m, double room_m,
                                     bool* roomy = nullptr);

/** The edge of a ledge whose top lies at @p top_z on @p m, fitted beside a ramp set against it
 * (Executor::ConfirmRampAtLedge): rays parallel to @p at's x (the ramp's axis, through its top's
 * far end) at lateral offsets from @p skip_m to @p reach_m on each side, 2 cm apart, start
 * @p back_m before @p at and march along x to the first known cell within 3 cm of the top
 * (FirstTopAlong, up to 2 @p back_m); the rays within @p skip_m of the axis would meet the ramp
 * itself, which lies level with the top when it rides it. A least-squares line through the
 * crossings, refitted once without those more than 2 cm off it, gives the edge's direction and
 * its crossing of the axis (half a cell into the first high cell, as FitLedgeEdge).
 * @returns the pose on the edge where the axis meets it, x square to it toward the top;
 * nullopt when fewer than @p min_side_rays rays of either side meet the top (the line would be
 * extrapolated across the ramp). */
std::optional<Pose2> FitLedgeEdgeBeside(const map::ElevationMap& m, const Pose2& at, double top_z,
                                        double skip_m, double reach_m, double back_m,
                                        int min_side_rays);

/** How far along its own axis a ramp whose top's far end lies at @p top (x up the ramp) must
 * move so that its top lies @p short_m short of the ledge edge @p edge (FitLedgeEdgeBeside),
 * measured where the ramp's axis meets the edge: negative moves it back. A ramp riding its
 * ledge has the edge behind its top (under it, or behind its near end when it lies on the top
 * whole): an edge more than @p behind_m behind the top, more than @p slack_m beyond it, or
 * turned more than @p max_turn_rad from the ramp's axis is not the ledge it rides: nullopt. */
std::optional<double> RampSetBack(const Pose2& top, const Pose2& edge, double behind_m,
                                  double short_m, double slack_m, double max_turn_rad);

}  // namespace rampart::planner::internal
