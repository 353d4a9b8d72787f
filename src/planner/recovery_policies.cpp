/** @file
 * The registry of the executor's recovery policies: one row a recovery, correction or
 * confirmation, with its cap and its parameters' error models (recovery_policies_internal.hpp).
 * The error models are the simulator's fault and noise model (docs/simulation.md): placement
 * sigma 4 mm, 1.5 deg (30 mm, 8 deg with encoder mis-calibration); the front camera's mounting
 * off up to 5 cm along its axis and 3 deg in yaw for a run; a frame's pose off by sigma 3 deg yaw,
 * 2 deg pitch, 2 cm; wheel slips of sigma 6 cm, 3 cm, 8 deg unseen by odometry; the pose
 * estimate's drift of 2-4 cm between sightings minutes apart; a wireless command lost 0.5-4 s
 * into a behaviour; a piece set up sigma 5 cm, 15 deg from its scenario pose.
 */
#include <fmt/format.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/constants_internal.hpp"
#include "planner/crossing_internal.hpp"
#include "planner/recovery_policies_internal.hpp"
#include "rampart/planner/mission.hpp"

namespace rampart::planner::internal {
namespace {

using P = PolicyParameter;
using U = PolicyUse;
using S = LoopStep;

// --- the parameters, by policy (the values are the executor's constants where it has one)

constexpr P kRetry[] = {
    {"MissionOptions::max_retries", 3, "count",
     "a wireless command is lost 0.5-4 s into a behaviour (hardware.lost_command, per behaviour): "
     "three independent losses of one behaviour are rarer than the run's other failures"}};
constexpr P kRetryPlace[] = {
    {"kPlaceCorrections", kPlaceCorrections, "count",
     "without recovery: a piece misses the 2 cm join tolerance by the arm's error (4 mm, 1.5 deg), "
     "a sighting's, or the estimate's drift since its neighbour was seen (2-4 cm); two more "
     "placements from the same stance bound the cost of such a miss"},
    {"kPlaceTol_m", kPlaceTol_m, "m",
     "a placed piece farther than this from its target is redone: 7 sigma of the arm's 4 mm"},
    {"kPlaceTolRad", kPlaceTolRad, "rad", "12 deg: 8 sigma of the arm's 1.5 deg"}};
constexpr P kRampBackOff[] = {
    {"kRampBackOff_m", kRampBackOff_m, "m",
     "the first release accepted lies within this of the ledge's face; the wheels bridge 3 cm"},
    {"kRampBackOffs", kRampBackOffs, "count",
     "without recovery: the ledge lies nearer than the estimate has it by the drift since it was "
     "seen (2-4 cm) and the map's 2 cm edge cells, against a top aimed 1.5 cm short"}};
constexpr P kReplan[] = {
    {"kReplans", kReplans, "count",
     "without recovery: a path fails on a map that misreads a few cells (a carried piece's "
     "shadow, a piece seen 2-4 cm off by the estimate's drift, inflated into the way); one fresh "
     "look re-reads them, a second bounds a slow one"}};
constexpr P kTurnedStance[] = {
    {"turned stances a placement", 2, "count",
     "the arm places wherever the target lies 0.035-0.445 m ahead: a stance as far from the "
     "target on another bearing serves as well; two bound the drives of one placement"}};
constexpr P kAcceptJoint[] = {
    {"kJointSeenTol_m", kJointSeenTol_m, "m",
     "the magnets pull a piece within 2 cm of flush; each of the two sightings errs by up to "
     "2 cm"},
    {"kPlaceTolRad", kPlaceTolRad, "rad", "the heading's bound, as for a placement"}};
constexpr P kCarryJoined[] = {
    {"kJointSeenTol_m", kJointSeenTol_m, "m",
     "where the neighbour's slot puts the piece, within the two sightings' 2 cm each"}};
constexpr P kCoveredJoint[] = {
    {"kPlaceTol_m", kPlaceTol_m, "m",
     "a block the upper wedge covers is where the seen wedge puts it, so the piece against it is "
     "held to the placement tolerance, not the loose 5 cm of an unseen neighbour"}};
constexpr P kPartialAssembly[] = {
    {"kAssembledTol_m", kAssembledTol_m, "m",
     "pieces seen minutes apart differ by the estimate's drift of 2-4 cm; a piece a slot away is "
     "8 cm off"},
    {"kAssembledTolRad", kAssembledTolRad, "rad",
     "15 deg: a set-up fault turns a piece sigma "
     "15 deg, the magnets square one within 10 deg"},
    {"kJoinTol_m", kJoinTol_m, "m", "pieces this close were joined by the magnets (1.2 cm pull)"}};
constexpr P kRelookPieces[] = {
    {"kRelook_m", kRelook_m, "m",
     "the downward camera's footprint is 1 m x 0.75 m ahead of the module: all pieces in the "
     "same frames, so no drift between their sightings"}};
constexpr P kRejoin[] = {
    {"lift turn", 20.0 * kPi / 180.0, "rad",
     "the pieces that came along turn with the robot; one left behind stays where it lay"}};
constexpr P kLookBehind[] = {
    {"kLookBehinds", kLookBehinds, "count",
     "every look adds motion (and the estimate's drift); two bound a mission's"},
    {"kLookBehind_m", kLookBehind_m, "m",
     "a wedge seen this near where it lay stayed behind: the tag's sighting errs by 2 cm, the "
     "lift carries a piece further"},
    {"kMagnetPullRad", kMagnetPullRad, "rad", "the magnets square a piece turned up to 10 deg"}};
constexpr P kReplaceRamp[] = {
    {"ramp set nearer after a drop", 0.03, "m",
     "a drop at the top is a gap wider than the 3 cm the wheels bridge"},
    {"ramp set back after a step", 0.02, "m",
     "a step is the drawer's front met: the ledge located up to 5 cm off by a camera mounted "
     "off along its axis"},
    {"kRampShort_m", kRampShort_m, "m", "a ramp's top is set this far short of its ledge"}};
constexpr P kFeltLedge[] = {
    {"kStepFront_m", kStepFront_m, "m",
     "the face the wheels met: the sensor module's 3.5 cm half-length, the wheels' 1.5 cm span "
     "ahead of it, the 0.5 cm probe and a 0.5 cm tick of travel"},
    {"kMaxRampShort_m", kMaxRampShort_m, "m",
     "a camera mounted 5 cm off along its axis shows the ledge as far off; 15 cm bounds it with "
     "the estimate's drift"}};
constexpr P kTrialSetDown[] = {
    {"kArmLift_m", kArmLift_m, "m",
     "a ramp riding a ledge higher than this rests where the arm cannot lift it again"},
    {"encoder bias", 0.03, "m",
     "mis-calibrated encoders put every placement off by up to 3 cm and 8 deg, more than the "
     "1.5 cm a ramp's top is aimed short: one landing shows it (kArmBiasSigmas)"}};
constexpr P kRelookDrawer[] = {
    {"kDrawerRegionArea_m2", kDrawerRegionArea_m2, "m^2",
     "the open drawer's top, less the slope's baseline and the footprint's erosion, is "
     "0.0096-0.019 m^2 by the grid's phase, either side of the terrain's default 0.01 m^2"},
    {"kSecondLook_m", kSecondLook_m[0], "m",
     "1.25 and 1.45 m before the label: beyond the camera's 0.6 m minimum range, the drawer whole "
     "in view"}};
constexpr P kEarlierLedge[] = {
    {"ledge rise", 0.08, "m",
     "a ledge the drawer's inside makes at least 8 cm up (a block's side); the search for pieces "
     "takes minutes, over which the drift smears the drawer out of the map"}};
constexpr P kFeelFront[] = {
    {"kFeelFront_m", kFeelFront_m, "m",
     "a camera mounted off along its axis (5 cm) and a wheel slip before the label was seen "
     "(as much) put the front up to 22 cm ahead, the arm gripping 2.5-17 cm"}};
constexpr P kFaceLabel[] = {
    {"kMaxDrift_m", kMaxDrift_m, "m",
     "the label seen within this of the map's is the drawers' (the estimate's drift while the "
     "ramp is carried)"}};
constexpr P kTurnedFronts[] = {
    {"kMaxDriftRad", kMaxDriftRad, "rad",
     "23 deg: fronts turned more are another object without recovery"},
    {"kMaxTurnedFrontsRad", kMaxTurnedFrontsRad, "rad",
     "45 deg: the reference sighting is itself off by the estimate's degrees; near the label "
     "there is no other front"}};
constexpr P kFarLabel[] = {
    {"kFarLabel_m", kFarLabel_m, "m",
     "a wheel slip (sigma 6 cm, 8 deg) or a lost command while the ramp is carried leaves the "
     "estimate tens of centimetres off"},
    {"kFarLabelTurnRad", kFarLabelTurnRad, "rad",
     "50 deg: the fronts' turn from the reference, the estimate's heading off by as much"},
    {"kFarLabelYaws", kFarLabelYaws[1], "rad",
     "turns of 0, +-26 and +-52 deg about the heading: 26 deg steps of the front camera's 60 deg "
     "view overlap, 52 deg each side covers the estimate's heading error after a slip"}};
constexpr P kReperceive[] = {
    {"viewpoint back", 0.75, "m",
     "the front camera sees nothing nearer than 0.6 m, so the edge the robot stopped at was never "
     "seen from there"},
    {"frames", 6, "count", "fresh measurements take over cells a wrong frame corrupted"}};
constexpr P kFreshMap[] = {
    {"kGapViewFrames", kGapViewFrames, "count",
     "frames fused with a wrong camera pose (sigma 3 deg yaw, 2 deg pitch) smear a table's edge; "
     "fresh frames alone do not"}};
constexpr P kSearchMaterial[] = {
    {"sides", 4, "count", "an unseen piece may lie beside a seen one, its tag hidden by it"}};
constexpr P kFreeGround[] = {
    {"nearest free cell", 0.08, "m",
     "the path planner clears only 6 cm round its start; the inflation is 8 cm"},
    {"farthest free cell", 0.35, "m", "the robot stops by itself at a drop on the way"}};
constexpr P kRejectFrame[] = {
    {"disagreeing share", 0.08, "share",
     "a frame's camera pose error tilts or shifts the whole surface it sees: 3 deg of pitch puts "
     "a table 5 cm off at 0.95 m"},
    {"height difference", 0.05, "m", "a cell disagrees beyond the map's own noise"}};
constexpr P kFeltEdge[] = {
    {"kFeltEdgeWindow_m", kFeltEdgeWindow_m, "m",
     "a camera mounted up to 5 cm off along its axis shifts both edges as much and the map "
     "widens the gap up to 2 cm: the near edge up to 7-8 cm off, 2 cm kept beyond"},
    {"kFeltFront_m", kFeltFront_m, "m",
     "a drive stopped at a drop: the edge this far ahead (the module's front and the 5 mm probe, "
     "less the 1.5 cm the wheels bridge, plus up to 4 mm of the last step)"},
    {"noise floor", 0.015, "m", "less is the map's cell noise, not the camera's mounting"}};
constexpr P kFeltEdgeCorrected[] = {
    {"kFeltCorrectionMin_m", kFeltCorrectionMin_m, "m",
     "an in-place turn moves the estimate under a centimetre (odometry noise); more is a tag's "
     "correction"},
    {"kFeltCorrectionMax_m", kFeltCorrectionMax_m, "m",
     "a larger correction is a wrong tag sighting, not the estimate's"}};
constexpr P kRecalibrateCamera[] = {
    {"kCameraDoubt_m", kCameraDoubt_m, "m",
     "a camera mounted up to 5 cm off along its axis reads the far edge as much off, the map "
     "widens the gap 2 cm more"},
    {"kTightSupport_m", kTightSupport_m, "m",
     "a camera mounted long reads a gap up to 5 cm wide and sets the bridge half that too far"},
    {"bias accepted", kCameraBiasMin_m, "m",
     "between 1.5 and 10 cm: less is noise, more another edge"}};
constexpr P kGapSideRoom[] = {
    {"kGapSideRoom_m", kGapSideRoom_m, "m",
     "the estimate drifts 4-9 cm and up to 9 deg between mapping the gap and setting the bridge "
     "down; the robot, 8.5 cm wide, crosses where the bridge lies"},
    {"kGapSideSearch_m", kGapSideSearch_m, "m", "how far beside the axis the gap's end is sought"}};
constexpr P kReplaceBridge[] = {
    {"kBridgeBeyondEdge_m", kBridgeBeyondEdge_m, "m",
     "the near end beyond the felt edge by more is set down on the far side"},
    {"kBridgeMinRest_m", kBridgeMinRest_m, "m",
     "the near end rests at least this before the felt edge (the library's minimum support)"}};
constexpr P kBackOff[] = {
    {"NavigationOptions::level_tolerance_m", 0.03, "m",
     "above its foot by more the robot stands on the structure, where no path is planned"}};
constexpr P kAlternativeStance[] = {
    {"kRunUp_m", kRunUp_m, "m", "a crossing or climb starts this far before the near end"},
    {"kAlternativeRunUps_m", kAlternativeRunUps_m[0], "m",
     "0.26, 0.32 and 0.14 m: a start blocked by the robot's footprint, a felt edge or a piece seen "
     "near it is a cell or two off"}};
constexpr P kStraightToZone[] = {
    {"kZoneBlind_m", kZoneBlind_m, "m",
     "the front camera's minimum range: nearer, no frame from "
     "here sees the cells again"},
    {"kZoneLevel_m", kZoneLevel_m, "m",
     "a frame's pitch error (2 deg) raises a far zone by centimetres; the goal test's 3 cm"}};

// confirmations
constexpr P kConfirmZone[] = {
    {"kConfirmZoneViews", kConfirmZoneViews, "count", "two downward views bound the drives"},
    {"kDownZoneWeight", kDownZoneWeight, "1/m^2",
     "1/sigma^2 with sigma 2 mm: the downward camera 0.47 m up at 1.6 mm a pixel"},
    {"kConfirmZoneShift_m", kConfirmZoneShift_m, "m",
     "less changes nothing: the goal test's 3 cm"}};
constexpr P kResightZone[] = {
    {"kZoneResightViews", kZoneResightViews, "count",
     "viewpoints tried before each crossing: the first may be out of reach (a side edge felt on "
     "the way) or show the zone cut"},
    {"kZoneResightShift_m", kZoneResightShift_m, "m",
     "the heading drifts up to 11 deg in minutes, moving a zone 1 m away by 0.2 m, the position "
     "by more"},
    {"kZoneResightSize_m", kZoneResightSize_m, "m",
     "a false blob (a pink reflection, a zone cut off) does not measure the same"}};
constexpr P kSeeZoneWhole[] = {
    {"kZoneWholeViews", kZoneWholeViews, "count", "stances tried a mission"},
    {"kZoneWholeView_m", kZoneWholeView_m, "m",
     "the 0.6 m minimum range, a 0.25 m zone's half-diagonal, the camera's 4.5 cm ahead, the "
     "drive's 5 cm and 0.1 m for a centre estimated from the far pixels alone"},
    {"kZoneWholeNear_m", kZoneWholeNear_m, "m",
     "the same less the centre's 0.1 m: on known free ground where no stance 1 m away is"}};
constexpr P kRemeasureGap[] = {
    {"kGapView_m", kGapView_m, "m", "the whole gap beyond the camera's 0.6 m minimum range"},
    {"kGapRemeasureTol_m", kGapRemeasureTol_m, "m", "the map's cell noise on the gap's width"}};
constexpr P kRelookGap[] = {
    {"kRelookGapTurn", kRelookGapTurn, "rad",
     "the arm sets a bridge 5-6 deg off, a 3 deg mounting yaw turns the gap as much: a bridge "
     "8-9 deg off still crossed"},
    {"kRelookGapAlong_m", kRelookGapAlong_m, "m",
     "the camera's 5 cm mounting error along its axis moves the gap as much"},
    {"kGapAlongCalibrated_m", kGapAlongCalibrated_m, "m",
     "with the camera's bias learnt: its estimate's 1 cm and the fit's, within a bridge-160's 2 cm "
     "beyond its minimum support"},
    {"kCalibratedBiasMax_m", kCalibratedBiasMax_m, "m",
     "a learnt bias beyond the camera's 5 cm mounting error and the estimate's 1.5 cm holds a "
     "slip"}};
constexpr P kSightGap[] = {
    {"kSightGapTurn", kSightGapTurn, "rad", "less is the fit's noise"},
    {"kSightGapAlong_m", kSightGapAlong_m, "m", "the camera's 5 cm mounting error along its axis"},
    {"kGapAlongCalibrated_m", kGapAlongCalibrated_m, "m",
     "with the camera's bias learnt: its estimate's 1 cm and the fit's"},
    {"kCalibratedBiasMax_m", kCalibratedBiasMax_m, "m",
     "a learnt bias beyond the camera's 5 cm mounting error and the estimate's 1.5 cm holds a "
     "slip"},
    {"kSightGapWidth_m", kSightGapWidth_m, "m",
     "a fit this much wider or narrower than the gap mapped is another edge"},
    {"kSightGapFarTurn", kSightGapFarTurn, "rad",
     "rough edges turned more are a table's side edge, not the gap seen askew"}};
constexpr P kStack[] = {
    {"kStackTol_m", kStackTol_m, "m",
     "a stacked joint closes within 1.2 cm of its support, which no magnet pulls it over; the "
     "piece's tag and its support's from a layer-mate 8 cm away err by 3 mm together: a piece "
     "seen nearer may have joined, and lifting it would lift its support"},
    {"kSightBack_m", kSightBack_m, "m",
     "the piece carried 0.3 m ahead (up to 0.17 m up) hides the ground out to 0.44 m from the "
     "downward camera; 0.2 m further back the support is in view"},
    {"kJoinTolRad", kJoinTolRad, "rad", "8 deg: the magnets join pieces turned under 10 deg"}};
constexpr P kLookOnArrival[] = {
    {"kArrivalLookSteps", kArrivalLookSteps, "count",
     "the downward camera, the one that reads the tags, sees 4-79 cm ahead over 1 m across: "
     "eight eighth turns put every piece within 0.8 m of the robot in its view"}};
constexpr P kDrift[] = {
    {"kDriftAgree_m", kDriftAgree_m, "m",
     "each placed piece's implied target errs by its tag's two sightings (1.5 mm) and their "
     "heading's error over the distance to the target (a wedge's 2.5 deg over 0.25 m): 1.5 cm"},
    {"kRetargetMax_m", kRetargetMax_m, "m",
     "the fetch round trip's drift is 2-4 cm: one piece seen farther may be another sighting"},
    {"kStanceSlack_m", kStanceSlack_m, "m",
     "the arm reaches 0.035-0.445 m ahead and 0.2 m aside: a target 0.3 m ahead allows 6 cm"},
    {"kRestances", kRestances, "count",
     "a stance driven to again is looked from again: a second drive bounds a drift seen twice"}};

constexpr P kRampAtLedge[] = {
    {"kRampRideUp_m", kRampRideUp_m, "m",
     "a tag's height at the stance errs by well under 1 cm, the ground's estimate as much; the "
     "lowest ledge a ramp is built for is 5 cm up"},
    {"kRampBeside_m", kRampBeside_m, "m",
     "the edge is fitted on rays from here beside the ramp's axis: its 4 cm half-width and a "
     "cell (a ramp riding the ledge lies level with its top)"},
    {"kRampBesideReach_m", kRampBesideReach_m, "m",
     "out to here: a ledge is climbed where its top continues 25 cm to each side"},
    {"kRampRideBack_m", kRampRideBack_m, "m",
     "a ramp riding its ledge may lie on the top whole, as far beyond the edge as the estimate "
     "drifted since the map: up to 20 cm after a long carry"},
    {"kRampEdgeTurn", kRampEdgeTurn, "rad",
     "the arm sets a ramp 5-6 deg off and the estimate's heading drifts a few degrees more: an "
     "edge turned more is another one"},
    {"kRampAtLedgeCorrections", kRampAtLedgeCorrections, "count",
     "re-placements a mission: the second checks the first's"}};

constexpr int kReplaceRampCap = 3, kReplaceBridgeCap = 2, kFarLabelCap = 2, kLookCap = 2;

const std::array<RecoveryPolicy, kRecoveryKinds> kPolicies = {{
    {"retry_turn", U::kRecovery, S::kAct, "a turn in place failed: turn again", kSharedCap, kRetry},
    {"retry_reconfigure", U::kRecovery, S::kAct,
     "a reconfiguration failed: reconfigure again, within max_retries", kSharedCap, kRetry},
    {"retry_open_drawer", U::kRecovery, S::kAct,
     "openDrawer failed: open again, within max_retries", kSharedCap, kRetry},
    {"retry_climb", U::kRecovery, S::kAct,
     "an unaided ledge climb failed: climb again, within max_retries", kSharedCap, kRetry},
    {"retry_pickup", U::kRecovery, S::kAct,
     "a pick-up failed: re-perceive the piece and pick it up again, within max_retries", kSharedCap,
     kRetry},
    {"retry_place", U::kCorrection, S::kAct,
     "a placement failed, or the piece landed off its target: pick it up and place it again",
     kSharedCap, kRetryPlace},
    {"ramp_back_off", U::kCorrection, S::kAct,
     "a ramp's release refused by its ledge (the target occupied): set it 1 cm back, release it "
     "again",
     kSharedCap, kRampBackOff},
    {"retry_crossBridge", U::kRecovery, S::kAct,
     "a crossing stopped: back off, re-fit the bridge, cross again, within max_retries", kSharedCap,
     kRetry},
    {"retry_climbRamp", U::kRecovery, S::kAct,
     "a climb up the ramp stopped: back down, re-fit the ramp, climb again, within max_retries",
     kSharedCap, kRetry},
    {"retry_back_off", U::kRecovery, S::kAct,
     "a command lost while reversing down a ramp: reverse the rest, within max_retries", kSharedCap,
     kRetry},
    {"replan", U::kCorrection, S::kDecide,
     "a stance, a foot or a drive's goal out of reach: look around, plan again", kSharedCap,
     kReplan},
    {"turned_stance", U::kCorrection, S::kDecide,
     "the placing stance is blocked or unknown: place from a stance as far, on another bearing",
     kSharedCap, kTurnedStance},
    {"accept_joint", U::kRecovery, S::kConfirm,
     "a piece off its target stands flush against its seen neighbour: the magnets joined it; "
     "it stays",
     kSharedCap, kAcceptJoint},
    {"carry_joined", U::kRecovery, S::kConfirm,
     "a piece picked up again came down where its joined neighbour puts it: place the pair as one",
     kSharedCap, kCarryJoined},
    {"covered_joint", U::kRecovery, S::kConfirm,
     "a piece set against a block its wedge covers: held to the placement tolerance", kSharedCap,
     kCoveredJoint},
    {"partial_assembly", U::kRecovery, S::kPerceive,
     "a part of a structure fetched assembled stands as designed: place only the others",
     kSharedCap, kPartialAssembly},
    {"relook_pieces", U::kRecovery, S::kPerceive,
     "a ramp fetched assembled does not stand as designed on the map: look at its pieces together",
     1, kRelookPieces},
    {"rejoin", U::kRecovery, S::kConfirm,
     "a piece stayed behind at the lift: set the rest against it, lift again", kSharedCap, kRejoin},
    {"look_behind", U::kRecovery, S::kConfirm,
     "a wedge whose joint is in doubt (a piece set against it unseen, outside the pull, or judged "
     "on its sighting from before the fetch) was not in view after the lift: look from its "
     "incline's side",
     kLookBehinds, kLookBehind},
    {"replace_ramp", U::kRecovery, S::kAct,
     "a climb stopped by the ramp (a drop, a step) or its foot out of reach: lift and set it again",
     kReplaceRampCap, kReplaceRamp},
    {"felt_ledge", U::kRecovery, S::kPerceive,
     "with replace_ramp after a step: set the ramp's top short of where the wheels felt it",
     kReplaceRampCap, kFeltLedge},
    {"trial_set_down", U::kRecovery, S::kPerceive,
     "a ramp fetched assembled, for a ledge higher than the arm lifts from: set it down once "
     "where it stands to learn the arm's bias",
     1, kTrialSetDown},
    {"relook_drawer", U::kRecovery, S::kPerceive,
     "no ledge in the open drawer on the map: look at it again in fresh frames", 2, kRelookDrawer},
    {"earlier_ledge", U::kRecovery, S::kDecide,
     "no ledge on this map, but an earlier one showed it while pieces were missing: choose on that",
     2, kEarlierLedge},
    {"feel_front", U::kRecovery, S::kAct,
     "no drawer front in the arm's reach: edge ahead until the wheels meet it", kSharedCap,
     kFeelFront},
    {"face_label", U::kRecovery, S::kPerceive,
     "the drawers' label seen, their fronts not: face the label and sight them again", kSharedCap,
     kFaceLabel},
    {"turned_fronts", U::kRecovery, S::kPerceive,
     "the fronts seen turned 23-45 deg from the reference: take them and the drift", kSharedCap,
     kTurnedFronts},
    {"far_label", U::kRecovery, S::kPerceive,
     "neither drawers nor label near the map's: turn in place to find the label, relocalize",
     kFarLabelCap, kFarLabel},
    {"reperceive", U::kRecovery, S::kPerceive,
     "no feature where the way is blocked: look at it again from further back", 2, kReperceive},
    {"fresh_map", U::kRecovery, S::kPerceive,
     "still no feature: characterize a map of fresh frames alone", 2, kFreshMap},
    {"search_material", U::kRecovery, S::kPerceive,
     "pieces unseen: look at the seen ones from all sides", 1, kSearchMaterial},
    {"free_ground", U::kRecovery, S::kAct,
     "the robot's cell hemmed in by the inflation: step onto the nearest free cell", kSharedCap,
     kFreeGround},
    {"reject_frame", U::kRecovery, S::kPerceive,
     "a front frame disagrees with the map: not fused (counted as the belief rejects it)",
     kSharedCap, kRejectFrame},
    {"felt_edge", U::kRecovery, S::kPerceive,
     "the wheels felt the gap's near edge elsewhere than the map: the bridge moves with it",
     kSharedCap, kFeltEdge},
    {"felt_edge_corrected", U::kRecovery, S::kPerceive,
     "a tag corrected the estimate where a drop was felt: the felt edge moves with it", kSharedCap,
     kFeltEdgeCorrected},
    {"recalibrate_camera", U::kRecovery, S::kPerceive,
     "a gap read too wide, or a bridge about to be built: place it from the felt near edge and a "
     "fresh look, and learn the camera's bias from the two",
     2, kRecalibrateCamera},
    {"gap_side_room", U::kRecovery, S::kDecide,
     "a gap feature near where the gap ends to one side: slide it along the edges", kSharedCap,
     kGapSideRoom},
    {"replace_bridge", U::kRecovery, S::kAct,
     "a crossing met the edge with the bridge beyond it: lift it, set it back along its axis",
     kReplaceBridgeCap, kReplaceBridge},
    {"back_off", U::kRecovery, S::kAct,
     "a crossing or climb stopped on the structure: reverse the way it came", kSharedCap, kBackOff},
    {"alternative_stance", U::kRecovery, S::kAct,
     "the start before a structure is out of reach: try starts further back and nearer", kSharedCap,
     kAlternativeStance},
    {"straight_to_zone", U::kRecovery, S::kAct,
     "across a bridge, no path into a zone within the camera's blind range: drive straight in", 1,
     kStraightToZone},
}};

const std::array<RecoveryPolicy, kConfirmKinds> kConfirmations = {{
    {"confirm_zone", U::kConfirmation, S::kConfirm,
     "the downward camera sees the zone whole: its extent from that view", kConfirmZoneViews,
     kConfirmZone},
    {"resight_zone", U::kConfirmation, S::kPerceive,
     "before crossing: see the goal zone again from viewpoints", kSharedCap, kResightZone},
    {"see_zone_whole", U::kConfirmation, S::kPerceive,
     "no complete sighting of the zone: look at it from beyond the minimum range", kZoneWholeViews,
     kSeeZoneWhole},
    {"remeasure_gap", U::kConfirmation, S::kConfirm,
     "before building a bridge, or when a gap's sides meet on the map: measure the gap again in "
     "fresh frames",
     2, kRemeasureGap},
    {"relook_gap", U::kConfirmation, S::kConfirm,
     "after the release: see the gap again; a bridge off it is placed again", 2, kRelookGap},
    {"sight_gap", U::kConfirmation, S::kConfirm,
     "before the release, holding the bridge: see the gap again and move the target", 2, kSightGap},
    {"stacked_joint", U::kConfirmation, S::kConfirm,
     "a piece set on a block: judged against the block as its layer-mates show it in the same look",
     kSharedCap, kStack},
    {"look_on_arrival", U::kConfirmation, S::kPerceive,
     "a region reached over a structure, some of the robot's pieces unseen: look around there",
     kSharedCap, kLookOnArrival},
    {"stance_drift", U::kConfirmation, S::kConfirm,
     "at the placing stance, two or more placed pieces seen moved alike beyond a fetch's drift: "
     "the target, the stance, the unseen placed pieces and the site move with them",
     kSharedCap, kDrift},
    {"ramp_at_ledge", U::kConfirmation, S::kConfirm,
     "a ramp released against its ledge: its bottom layer seen riding the ledge is set back "
     "against the edge fitted beside it",
     kRampAtLedgeCorrections, kRampAtLedge},
}};

}  // namespace

std::span<const RecoveryPolicy> RecoveryPolicies() { return kPolicies; }
std::span<const RecoveryPolicy> ConfirmPolicies() { return kConfirmations; }

const RecoveryPolicy& PolicyOf(RecoveryKind kind) {
  return kPolicies.at(static_cast<std::size_t>(kind));
}
const RecoveryPolicy& PolicyOf(ConfirmKind kind) {
  return kConfirmations.at(static_cast<std::size_t>(kind));
}

std::optional<RecoveryKind> RecoveryKindNamed(std::string_view name) {
  for (std::size_t i = 0; i < kPolicies.size(); ++i)
    if (kPolicies[i].name == name) return static_cast<RecoveryKind>(i);
  return std::nullopt;
}

RecoveryKind RetryOfTraverse(std::string_view action) {
  if (action == "climbRamp") return RecoveryKind::kRetryClimbRamp;
  if (action == "crossBridge") return RecoveryKind::kRetryCrossBridge;
  throw std::invalid_argument(fmt::format("no retry for the traverse action '{}'", action));
}

const char* PolicyUseName(PolicyUse use) {
  switch (use) {
    case PolicyUse::kRecovery:
      return "recovery";
    case PolicyUse::kCorrection:
      return "correction";
    case PolicyUse::kConfirmation:
      return "confirmation";
  }
  return "?";
}

const char* LoopStepName(LoopStep step) {
  switch (step) {
    case LoopStep::kPerceive:
      return "perceive";
    case LoopStep::kDecide:
      return "decide";
    case LoopStep::kAct:
      return "act";
    case LoopStep::kConfirm:
      return "confirm";
  }
  return "?";
}

namespace {

// a confirmation is never counted: without a cap a mission it is bounded per occasion (its
// parameters say how)
std::string CapText(const RecoveryPolicy& p) {
  if (p.cap != kSharedCap) return std::to_string(p.cap);
  return p.use == PolicyUse::kConfirmation ? "per occasion" : "shared";
}

void AppendRows(std::string& s, std::span<const RecoveryPolicy> policies) {
  for (const RecoveryPolicy& p : policies) {
    std::string params;
    for (const PolicyParameter& q : p.parameters) {
      params += fmt::format("{}`{}` = {:g} {}: {}", params.empty() ? "" : "; ", q.name, q.value,
                            q.unit, q.error_model);
    }
    s += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", p.name, PolicyUseName(p.use),
                     LoopStepName(p.step), CapText(p), p.situation, params);
  }
}

}  // namespace

std::string PolicyTableMarkdown() {
  std::string s =
      "| kind | use | step | cap | situation | parameters (value: error model) |\n"
      "|---|---|---|---|---|---|\n";
  AppendRows(s, kPolicies);
  AppendRows(s, kConfirmations);
  return s;
}

}  // namespace rampart::planner::internal

namespace rampart::planner {

std::vector<std::string> RecoveryKindNames() {
  std::vector<std::string> out;
  for (const internal::RecoveryPolicy& p : internal::RecoveryPolicies()) out.emplace_back(p.name);
  return out;
}

}  // namespace rampart::planner
