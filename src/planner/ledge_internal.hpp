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

}  // namespace rampart::planner::internal
