/** @file
 * The executor's parameters (internal to the planner): stances, tolerances, view distances and
 * recovery bounds, each with the error model it stands for.
 */
#pragma once

#include <array>
#include <cstddef>

#include "rampart/common/geometry.hpp"
#include "rampart/common/units.hpp"

namespace rampart::planner::internal {

constexpr double kStance_m = 0.30;  // the arm works on targets this far ahead (reach 0.035-0.445)
// the arm grasps a piece whose base lies at most this far above the robot's ground (a piece set
// on one block, 8 cm up; not one on two blocks, 16 cm up)
constexpr double kArmLift_m = 0.10;
// "visit ZONE" is done when the robot's centre is inside the zone's perceived extent shrunk by this
// on every side (at most a quarter of the extent's smaller side, so a small zone has an inside)
constexpr double kInZoneMargin_m = 0.03;
constexpr double kZoneViewpoint_m = 0.8;
/** straight_to_zone: a zone nearer than this is not seen again from where the robot stands (the
 * front camera's minimum range), and it must lie this near the robot's level (on its table). */
constexpr double kZoneBlind_m = 0.6;
constexpr double kZoneLevel_m = 0.03;
/** see_zone_whole: a zone with no complete sighting (part or all of its blob nearer than the
 * front camera's 0.6 m minimum range, so without depth) is looked at from this far from its
 * estimated centre: the minimum range, plus a 0.25 m zone's half-diagonal (0.18 m, at any yaw),
 * the camera's 4.5 cm ahead of the pose, the drive's 5 cm tolerance and 0.1 m for the error of
 * a centre estimated from the far pixels alone (the near ones have no depth). */
constexpr double kZoneWholeView_m = 1.0;
/** A bump on the map that may be an unseen piece (UnexplainedPieceBumps) is looked at from this
 * far: the downward camera's footprint runs 0.045-0.795 m ahead of the pose, so the piece lies
 * mid-footprint, 0.35 m from either end, beyond a drive's 6 cm tolerance and the bump's few
 * centimetres of error. At most kPieceBumpViews bumps a search. */
constexpr double kPieceBumpView_m = 0.45;
constexpr int kPieceBumpViews = 6;
/** see_zone_whole's nearer stance, on known free ground only: the same bound without the 0.1 m
 * for the centre's error (0.6 + 0.18 + 0.045 + 0.05 m), where no stance 1 m away is free. */
constexpr double kZoneWholeNear_m = 0.88;
/** A surface whose top lies less than this below the front camera (or above it) hides a zone on
 * it: seen from 1.5 m its top is under 1.5 deg below the camera's axis, and a 25 cm zone on it
 * spans about a pixel and a half of the camera's rows (0.19 deg each), at the blob detector's
 * limit (BeliefOptions::min_blob_px) and under the grazing view's depth noise. */
constexpr double kHiddenTopBelowCamera_m = 0.04;
// see_zone_whole: stances tried a mission (each reached one looks in kZoneWholeFrames frames)
constexpr int kZoneWholeViews = 4;
constexpr int kZoneWholeFrames = 3;
// confirm_zone: at most this many zones taken from the downward camera a mission
constexpr int kConfirmZoneViews = 2;
// confirm_zone: the weight of a downward sighting in the zone's extent (SeenLabel::extent_weight):
// 1/sigma^2 with sigma 2 mm, the camera looking straight down from 0.47 m (its 40 cm stem on the
// 7 cm sensor body) at 1.6 mm a pixel
constexpr double kDownZoneWeight = 1.0 / (0.002 * 0.002);
// resight_zone tries at most this many viewpoints before crossing
constexpr std::size_t kZoneResightViews = 3;
// the arm opens a drawer whose front is 2.5-17 cm ahead of the robot's pose (sensor module front)
constexpr double kDrawerReach_m = 0.11;  // re-estimate a far zone from this far (min range 0.6 m)
// the approach to a drawer front turns the robot to the drawers' normal (as first faced from the
// floor) when its heading is further than this from it (1.7 deg) before its last leg
constexpr double kDrawerFacing_rad = 0.03;
// a drive to the drawer front stopped (by a step, or by a drop and replanned) further than this
// off the drawers' normal was on a leg to the side, and the robot is turned to the normal where
// it stopped; nearer, it drove straight in and met the front (30 deg: the estimate's heading
// drifts by up to about 20 deg over an Experiment I mission, the turns' scale error, so a normal
// stored from the floor is no finer than that, and turning to it can turn the robot off a front
// it met square)
constexpr double kDrawerSideLeg_rad = 0.52;
// recovery feel_front: the robot edges at most this far ahead to meet a drawer front not in reach
constexpr double kFeelFront_m = 0.20;
constexpr double kPlaceTol_m = 0.03;   // a placed piece farther than this from its target is redone
constexpr double kPlaceTolRad = 0.21;  // 12 degrees
constexpr double kJoinTol_m = 0.020;  // a piece of a structure must abut its neighbour this closely
constexpr double kJoinTolRad = 0.14;  // 8 degrees
constexpr double kRampBackOff_m = 0.01;  // a ramp refused by its ledge is set this much back
/** ramp_back_off: a ramp whose release the ledge refuses (the target occupied: its top would go
 * into the ledge) is set kRampBackOff_m back and released again, at most this many times a
 * placement without recovery. The top is aimed kRampShort_m (1.5 cm) short, less its top's
 * set-back; it is refused when the ledge lies nearer than the estimate has it, by the estimate's
 * drift since the ledge was last seen (2-4 cm between sightings minutes apart) and the map's edge
 * cells (2 cm, read 1-2 cm into the top): 6 steps of 1 cm cover both. The structure stays in the
 * gripper, so a step costs one release; the first accepted lies within 1 cm of the face, which
 * the wheels bridge (3 cm). */
constexpr int kRampBackOffs = 6;
constexpr double kLooseTol_m = 0.05;  // against a neighbour that could not be seen
/** stacked_joint: a piece set on a block is picked up and placed again only when it lies farther
 * than this from where the block puts it. A stacked joint closes only within 1.2 cm of its
 * support's centre, and no magnet pulls a piece over the block below it (they pull sideways,
 * against a face of the layer it rests on); the piece's tag and its support, as a layer-mate 8 cm
 * away shows it, err by 3 mm together (1-2 mm a tag, a wedge's heading 2 deg over 8 cm). A piece
 * seen nearer may have joined, and picking it up again would lift its support and all on it. */
constexpr double kStackTol_m = 0.015;
// stacked_joint: how far a placed piece's sighting by its tag errs (the downward camera, 1-2 mm
// in position) and in heading: a block's flat tag seen from above, 0.3 deg; a wedge's on its
// 45 deg incline, 2.5 deg
constexpr double kTagSeen_m = 0.0015;
constexpr double kBlockHeadingRad = 0.3 * kPi / 180.0;
constexpr double kWedgeHeadingRad = 2.5 * kPi / 180.0;
/** A piece set on a block is aimed from its support seen this far behind the placing stance: the
 * piece carried kStance_m ahead (its far face 0.34 m ahead), lifted from the ground or from a
 * block (its top up to 0.17 m up), hides the ground out to 0.44 m ahead from the downward camera
 * 0.47 m above the robot's centre; from 0.20 m further back the support's tag (5.6 cm) lies
 * 0.47-0.53 m ahead, in view. */
constexpr double kSightBack_m = 0.20;
// RetargetAtStance: a target re-computed from the stance farther than this from the first one is
// against another sighting (a piece pulled along, a tag confused), not the estimate's drift (2-4 cm
// between sightings minutes apart, twice that as a bound)
constexpr double kRetargetMax_m = 0.08;
/** RetargetAtStance: a move beyond kRetargetMax_m is the estimate's drift when two or more placed
 * pieces seen from the stance show it alike: each one's motion between its two sightings puts the
 * target within this of where the nearest one's does. Each implied target errs by the two
 * sightings of its tag (1.5 mm each, kTagSeen_m) and by their headings' error over the distance
 * from the piece to the target (a wedge's 2.5 deg, kWedgeHeadingRad, over up to 0.25 m: 1.1 cm,
 * 1.5 cm for two sightings); a piece pulled along or a confused tag moves by its own motion. */
constexpr double kDriftAgree_m = 0.02;
/** A stance this far from where the drift the placed pieces show puts it is driven to again
 * before the release (the arm's reach, 0.035-0.445 m ahead and 0.20 m to either side, leaves a
 * target 0.30 m ahead some 6 cm either way, kStance_m); at most kRestances times a placement. */
constexpr double kStanceSlack_m = 0.06;
constexpr int kRestances = 2;
// PlaceAgain: a piece seen off its target is placed again at most this many times without
// recovery. A piece misses the 2 cm join tolerance by the arm's error (4 mm, 1.5 deg a placement),
// a sighting's, or the estimate's drift since its neighbour was seen (2-4 cm): two more placements
// from the same stance bound the cost of such a miss
constexpr int kPlaceCorrections = 2;
// Correct("replan") without recovery: a stance or a foot the path planner could not reach is
// planned again from a fresh look around at most this many times. A path fails on a map that
// misreads a few cells (a carried piece's shadow, a piece seen 2-4 cm off by the estimate's
// drift, inflated into the way); one fresh look re-reads them, a second bounds a slow one
constexpr int kReplans = 2;
// accept_joint: a piece seen this close to flush against its seen neighbour was joined by the
// magnets (their pull reaches 2 cm; each of the two sightings errs by up to 2 cm)
constexpr double kJointSeenTol_m = 0.04;
// a drive stopped at a drop: the edge this far ahead of the pose. The drop is sensed 5 mm before
// the sensor module's front (4.5 cm ahead), and the wheels bridge 1.5 cm either side of that
// point: the robot stops once the whole span is past the edge, 3.5 cm ahead, or up to 4 mm later
// (the last control step)
constexpr double kFeltFront_m = 0.037;
constexpr double kMagnetSpare_m = 0.003;  // a piece is sent this far off flush (magnets close it)
/** The arm's bias learnt from re-perceived placements is applied only where its running mean lies
 * beyond kArmBiasSigmas standard errors of what the placement's own noise gives: the arm's 4 mm
 * and 1.5 deg a placement with the landing's sighting (1-2 mm; a wedge's heading 1 deg) make
 * kArmNoise_m and kArmNoiseRad a sample, over sqrt(samples) for their mean. Three standard
 * errors pass a mean of noise alone 1 % of the time (its length, in the plane) and 0.3 % (its
 * heading), and a mis-calibrated encoder's 3 cm and 8 deg at the first sample. */
constexpr double kArmNoise_m = 0.0045;
constexpr double kArmNoiseRad = 1.8 * kPi / 180.0;
constexpr double kArmBiasSigmas = 3.0;
constexpr double kLedgeRoom_m = 0.25;  // a platform's top must continue this far beside the ramp
// the step between the points a platform's ledge is tried at along its edge (LedgeClimbPoint):
// the map's 2 cm cell, as the room RoomOnTop asks for can lie between a corner and a piece on
// the top in a few centimetres
constexpr double kLedgeSlide_m = 0.02;
// look_on_arrival: the turns of the look around where a structure led (eighth turns: the
// downward camera's 1 m x 0.75 m view ahead covers the ground within 0.8 m of the robot)
constexpr int kArrivalLookSteps = 8;
constexpr double kLedgeView_m = 0.90;  // a platform's ledge is looked at again from this far
constexpr int kLedgeViewFrames = 6;    // fresh frames fused for that look
// a fresh edge farther than this from the map's is not taken: the estimate drifts up to 10 cm
// and 9 deg between the map's look and the placement (the reconfiguration's and the carry's
// turns, no tag of the world in view), and the edge's fit adds a cell; FitLedgeEdge searches
// 0.25 m either side of the map's edge, and nothing else at the top's height lies that near
constexpr double kLedgeRelookMax_m = 0.20;
constexpr double kGapView_m = 0.80;  // a gap is looked at again from this far before its middle
constexpr int kGapViewFrames = 6;    // fresh frames fused for that look
constexpr double kGapRemeasureTol_m = 0.02;
// a front camera mounted off along its axis (up to 5 cm as the simulator's per-run fault
// models it) reads a gap's far edge off by as much: recalibrate_camera re-measures a gap wider
// than the pieces serve only when they serve one this much narrower
constexpr double kCameraDoubt_m = 0.08;
// recalibrate_camera before building: a bridge that would rest less than this beyond the
// library's minimum support on each side of the gap as measured is at its limit, where a camera
// mounted long (a gap read up to 5 cm wide) sets it half that too far
constexpr double kTightSupport_m = 0.01;
// relook_gap: a released bridge is off the gap seen again when turned this much from its normal
// (the arm sets a bridge 5-6 deg off its target, and a 3 deg mounting yaw of the front camera
// turns the gap it sees by as much: up to 8-9 deg together, a bridge still crossed) or its
// middle is
// this far from the gap's along it (the camera's 5 cm mounting error along its axis moves the
// gap it sees by as much, the pieces' tags, on the other camera, not)
constexpr double kRelookGapTurn = 10.0 * kPi / 180.0;
constexpr double kRelookGapAlong_m = 0.065;
// sight_gap: the gap seen again before the release, holding the bridge, moves the target only
// when it is turned or shifted along its axis this much from the mapped one (less is the fit's
// noise)
constexpr double kSightGapTurn = 5.0 * kPi / 180.0;
constexpr double kSightGapAlong_m = 0.065;
// relook_gap and sight_gap once the camera's bias along its axis is learnt (its fresh frames
// corrected): the gap seen then is off only by the bias's estimate (the median of 13 near-edge
// crossings against the felt edge: about 1 cm) and the fit's middle (two lines of 8 or more
// crossings at 1-1.5 cm RMS: under 1 cm); a bridge-160 on a 16 cm gap has 2 cm beyond its minimum
// support on each side
constexpr double kGapAlongCalibrated_m = 0.02;
// recalibrate_camera: a camera near edge this far from the felt one, either way, is the camera's
// bias; less is the estimate's noise (the camera agrees), more is another edge
constexpr double kCameraBiasMin_m = 0.015;
constexpr double kCameraBiasMax_m = 0.10;
// ...only for a learnt bias within the front camera's mounting error along its axis (5 cm,
// perception.camera_miscalibration) and the estimate's 1.5 cm: a larger one holds a slip too
constexpr double kCalibratedBiasMax_m = 0.065;
// recalibrate_camera before building: the fresh look's two edges may disagree in direction by
// this much and still give the gap's width. Only where each crosses the axis counts (a line of 9
// or more crossings within 1 cm RMS: its intercept good to about 0.3 cm); the near edge lies at
// the fresh frames' near end, where the 2 cm cells are sparse, and its slope over 24 cm of
// crossings quantized to a cell is good only to about 2.5 deg (3.5 deg for the two's difference)
constexpr double kFreshWidthDisagree = 12.0 * kPi / 180.0;
// sight_gap: a fit this much wider or narrower than the gap mapped, or its middle this far from
// the target, is another edge (a table's far end), not the gap
constexpr double kSightGapWidth_m = 0.06;
constexpr double kSightGapFar_m = 0.20;
// sight_gap's second look: edges roughly turned more than this from where the look was aimed are
// another edge (a table's side edge, square to the gap's), not the gap seen askew by an estimate
// whose heading drifted (8-16 deg over an assembly's drives and a carry)
constexpr double kSightGapFarTurn = 30.0 * kPi / 180.0;
// sight_gap: a gap seen this much narrower than the working map measured it
constexpr double kSightGapNarrower_m = 0.04;
constexpr double kSightGapRms_m = 0.015;
constexpr double kSightGapDisagree = 5.0 * kPi / 180.0;
constexpr double kGapSideSearch_m = 0.50;  // gap_side_room: how far beside the axis it looks
// look_behind: at most this many looks (a mission) at a lifted structure's piece whose joint is
// in doubt, from its tag's side; a piece seen this near where it lay (and nearer than where the
// lift carried it) stayed behind
constexpr int kLookBehinds = 2;
constexpr double kMagnetPullRad = 10.0 * kPi / 180.0;  // magnets square a piece this far turned
constexpr double kLookBehind_m = 0.06;
constexpr double kGapDoubt_m = 0.06;  // looks that disagree: the gap may be this much wider  // the
                                      // fresh look decides when wider by more
constexpr double kRunUp_m = 0.20;     // a crossing or climb starts this far before the near end
// where else it may start when that start is out of reach (recovery: alternative_stance)
constexpr std::array<double, 3> kAlternativeRunUps_m = {0.26, 0.32, 0.14};
// pieces already standing as a design's (paper §V-A: the ramp fetched assembled) agree with it
// this closely: the pieces are seen in frames minutes apart, between which the pose estimate
// drifts by 2-4 cm (Experiment I: 3.0-4.2 cm between the ramp's two wedges in 5 of 20 seeds),
// while a piece truly a slot away is 8 cm off
constexpr double kAssembledTol_m = 0.05;
/** Recovery `relook_pieces`: the pieces of a structure that does not stand as designed on the
 * map are looked at again from this far before their centre (m; the downward camera's footprint
 * is 1 m x 0.75 m in front of the module). */
constexpr double kRelook_m = 0.45;
constexpr double kAssembledTolRad = 0.26;  // 15 degrees
constexpr double kDrawerView_m = 1.0;  // the drawers are looked at from this far (depth >= 0.6 m)
constexpr double kMaxDrift_m = 0.45;   // a label seen farther than this from the map's is another
constexpr double kMaxDriftRad = 0.40;  // ... and fronts turned more than 23 degrees, others
/** Recovery `turned_fronts`: the fronts, fitted around the label within kMaxDrift_m, are the
 * drawers' up to this turn from their reference sighting (45 degrees). */
constexpr double kMaxTurnedFrontsRad = 0.785;
/** Recovery `far_label`: the drawers' label is looked for up to this far from the map's (m),
 * turning in place by these (rad, about the heading), and its fronts accepted up to this turn
 * from their reference sighting (50 degrees). */
constexpr double kFarLabel_m = 1.0;
constexpr double kFarLabelYaws[] = {0.0, 0.45, -0.45, 0.9, -0.9};
constexpr double kFarLabelTurnRad = 0.87;
constexpr double kRampShort_m = 0.015;  // a ramp's top is set this far short of its ledge
/** Confirmation `ramp_at_ledge` (Executor::ConfirmRampAtLedge). A ramp's bottom-layer piece whose
 * base is seen more than kRampRideUp_m above the robot's ground rides its ledge: at the stance a
 * tag's height errs by well under a centimetre and the ground's estimate by about as much, and
 * the lowest ledge a ramp is built for is 5 cm up. The ledge's edge is then fitted on rays
 * kRampBeside_m to kRampBesideReach_m beside the ramp's axis (its 4 cm half-width and a cell of
 * the map; a ledge is climbed where its top continues kLedgeRoom_m to each side). The edge found
 * may lie kRampEdgeSlack_m (a cell) beyond the ramp's top, or up to its length and
 * kRampRideBack_m behind it and be turned kRampEdgeTurn from
 * the ramp's axis (the arm sets a ramp 5-6 deg off its target and the estimate's heading drifts
 * a few degrees more between the map and the release). At most kRampAtLedgeCorrections
 * re-placements a mission. */
constexpr double kRampRideUp_m = 0.03;
constexpr double kRampBeside_m = 0.06;
constexpr double kRampBesideReach_m = 0.20;
constexpr double kRampEdgeSlack_m = 0.02;
// ramp_at_ledge: a ramp riding its ledge may lie on its top whole, beyond the edge by as much as
// the estimate drifted between the map that located the ledge and the release: up to 20 cm after
// a long carry whose fresh look at the ledge was refused (its heading off by 8-11 deg over 1.5 m)
constexpr double kRampRideBack_m = 0.25;
constexpr double kRampEdgeTurn = 15.0 * kPi / 180.0;
constexpr int kRampAtLedgeCorrections = 2;
/** A climb stopped by a step: the face the wheels met is this far ahead of the pose (the sensor
 * module's front half-length 4.5 cm, the 0.5 cm probe beyond it and the 1.5 cm the wheels span
 * ahead of that: 6.5 cm when the step is met, less up to a tick of travel, 0.5 cm, by which the
 * face was passed before the tick that met it). */
constexpr double kStepFront_m = 0.06;
// the sensor module's front half (paper: a 9 cm module, the robot's pose at its centre): the
// wheels' support point this far ahead of the pose
constexpr double kSensorFrontHalf_m = 0.045;
constexpr double kMaxRampShort_m = 0.15;           // felt_ledge: a ramp's top never further back
constexpr double kBlockSide_m = 0.08;              // a block's side (paper: 80 mm cubes)
constexpr double kSecondLook_m[2] = {1.25, 1.45};  // the drawer looked at again from these
/** Recovery `relook_drawer`: the smallest region its fresh map keeps (m^2). An open drawer's top
 * is 0.25 m x 0.45 m: the slope's baseline and the footprint's erosion (terrain::SegmentRegions)
 * take 5 of its 12-13 cells from each end, leaving 2-3 x 12-16 cells, 0.0096-0.019 m^2, on both
 * sides of the terrain's default 0.01 m^2 by the grid's phase alone (at the worst phase 2 x 12
 * cells, 0.0096 m^2). */
constexpr double kDrawerRegionArea_m2 = 0.005;

}  // namespace rampart::planner::internal
