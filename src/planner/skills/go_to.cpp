/** @file
 * The mission executor's skill go_to/visit: zone approach.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** Confirmation (`resight_zone`, the normal loop): before crossing the bridge @p d lying at @p lies
 * to the goal's side, the @p color zone is seen again in fresh frames, its earlier sightings set
 * aside. The zone was located minutes before, and since then the robot's estimate may have drifted
 * (a wheel slip, a turn's scale error: 10 deg put the robot 17 cm beside the zone it believed it
 * was in); across the bridge the zone is nearer than the camera's 0.6 m minimum range and no
 * tag corrects the estimate, so this is the last look. Seen from this side of the gap, 0.85-1.4
 * m from the zone's centre, from beside the bridge (whose 8 cm top, above the camera, would hide
 * the zone): up to three such viewpoints are tried, in turn, until one is reached and its
 * frames show the zone whole. A sighting counts within 0.5 m of the old centre when its extent
 * measures as the old one did (ZoneSeenAgain, crossing_internal.hpp); otherwise the old sightings
 * are put back. */
MaybeEnd Executor::ResightZone(const std::string& color, const Pose2& lies, const Design& d) {
  const std::optional<SeenLabel> before = belief_.Label(color);
  if (!before || !before->extent) return {};
  const Position2 zone = before->Center();
  double x0 = 1e9, x1 = -1e9;
  for (const Design::Piece& p : d.pieces) {
    x0 = std::min(x0, p.pose.x() - 0.04);
    x1 = std::max(x1, p.pose.x() + 0.04);
  }
  // every viewpoint that sees the zone past the bridge, in order of preference: the first
  // may be out of reach (a table's side edge felt on the way) or show the zone cut
  std::vector<Position2> views;
  for (const double back : {0.30, 0.45}) {
    for (const double side : {0.30, -0.30, 0.20, -0.20, 0.40, -0.40}) {
      const Position2 v = lies * Position2(x0 - back, side);
      const double dist = (zone - v).norm();
      if (dist < 0.85 || dist > 1.4 || !IsStandable(v)) continue;
      // the line of sight passes the bridge's cells with room to spare
      bool clear = true;
      for (double t = 0; t <= 1.0 && clear; t += 0.02) {
        const Position2 q = lies.Inverse() * (v + t * (zone - v));
        clear = !(q.x() > x0 - 0.02 && q.x() < x1 + 0.02 && std::abs(q.y()) < 0.10);
      }
      if (clear) views.push_back(v);
    }
  }
  if (views.empty()) return {};
  // bounded: at most kZoneResightViews viewpoints
  std::size_t tried = 0;
  for (const Position2& view : views) {
    // an edge felt on the way to an earlier viewpoint may have closed this one
    if (tried >= kZoneResightViews || (tried > 0 && !IsStandable(view))) continue;
    ++tried;
    Confirm(ConfirmKind::kResightZone,
            fmt::format("see the {} zone again from {:.2f}, {:.2f} before crossing (its "
                        "centre {:.2f}, {:.2f} is the mean of {} sightings)",
                        color, view.x(), view.y(), zone.x(), zone.y(), before->sightings));
    const Position2 to = zone - view;
    RAMPART_ASSIGN_OR_END(const Reach drove,
                          DriveTo(view, 0.05, std::atan2(to.y(), to.x()), "look at the goal"));
    if (drove != Reach::kArrived) {
      Emit("note", fmt::format("the viewpoint {:.2f}, {:.2f} was not reached", view.x(), view.y()));
      continue;
    }
    std::vector<SeenLabel> old = belief_.TakeLabels(color);
    for (int f = 0; f < 4; ++f) Observe();
    const std::optional<SeenLabel> now = belief_.Label(color);
    if (!now || !now->extent || !ZoneSeenAgain(*before->extent, *now->extent)) {
      belief_.RestoreLabels(std::move(old));
      Emit("note",
           now && now->extent
               ? fmt::format("the {} zone seen again at {:.2f}, {:.2f} ({:.2f} x {:.2f} m) is "
                             "not the one located at {:.2f}, {:.2f} ({:.2f} x {:.2f} m): its "
                             "earlier estimate stays",
                             color, now->Center().x(), now->Center().y(), now->extent->Size().x(),
                             now->extent->Size().y(), zone.x(), zone.y(),
                             before->extent->Size().x(), before->extent->Size().y())
               : fmt::format("the {} zone was not seen whole again: its earlier estimate stays",
                             color));
      continue;
    }
    Emit("perception",
         fmt::format("{} zone seen again: centre {:.2f}, {:.2f} (was {:.2f}, {:.2f}), extent "
                     "{:.2f} x {:.2f} m",
                     color, now->Center().x(), now->Center().y(), zone.x(), zone.y(),
                     now->extent->Size().x(), now->extent->Size().y()),
         "detected");
    return {};
  }
  return {};
}

double Executor::ZoneMargin(const SeenLabel& l) {
  if (!l.extent) return kInZoneMargin_m;
  return std::min(kInZoneMargin_m, 0.25 * l.extent->Size().minCoeff());
}

/** Confirmation `confirm_zone` (the normal loop): the last frame of the downward camera (every
 * Observe captures one) shows the zone @p l whole on the robot's own level, and that sighting is
 * the same zone (ZoneSeenAgain) with its centre more than kConfirmZoneShift_m from the believed one
 * (ZoneSightingCorrects): the zone is taken as the downward camera measured it, in the
 * estimate the robot has now, and the approach goes on to its centre. The zone was located
 * from the other table minutes before (resight_zone's look is the last the front camera can
 * take: across the gap the zone is nearer than its 0.6 m minimum range), and the turns and the
 * crossing since drift the estimate by degrees with no tag of the world in view. Once per
 * sighting, at most kConfirmZoneViews a mission. @returns whether the zone was re-taken. */
bool Executor::ConfirmZone(const TaskGoal& g, const SeenLabel& l) {
  if (!g.zone || !l.extent || !belief_.last_down() || confirm_zone_ >= kConfirmZoneViews)
    return false;
  const double ground_z = robot_.EstimatedPose().z_m;
  if (std::abs(l.position.z() - ground_z) > kZoneLevel_m) return false;  // not on its level
  const auto cls = perception::ColorClassNamed(g.color);
  if (!cls) return false;
  const auto seen = ZoneInDownFrame(*belief_.last_down(), *cls, ground_z);
  if (!seen || !ZoneSightingCorrects(*l.extent, *seen)) return false;
  Confirm(ConfirmKind::kConfirmZone,
          fmt::format("the downward camera sees the {} zone whole at {:.2f}, {:.2f} "
                      "({:.2f} x {:.2f} m), {:.3f} m from where it was believed "
                      "({:.2f}, {:.2f}): the robot is not in it; take it as seen from "
                      "here and drive in",
                      g.color, seen->Center().x(), seen->Center().y(), seen->Size().x(),
                      seen->Size().y(), (seen->Center() - l.Center()).norm(), l.Center().x(),
                      l.Center().y()));
  ++confirm_zone_;
  SeenLabel z = l;
  z.position.x() = seen->Center().x();
  z.position.y() = seen->Center().y();
  z.extent = *seen;
  z.extent_weight += kDownZoneWeight;
  belief_.TakeLabels(g.color);
  belief_.RestoreLabels({z});
  return true;
}

/** Perception step `see_zone_whole` (the normal loop): the @p color zone has no complete sighting
 * — its blob, or part of it, lies nearer than the front camera's 0.6 m minimum range and has no
 * depth, so no extent (and no goal test) comes of it however near the robot drives. The robot
 * backs off to a stance kZoneWholeView_m from the zone's estimated centre (@p guess at first:
 * the centre of the incomplete sightings, or a depthless blob's ray cast on its ground; then the
 * label's centre as the stances' frames re-estimate it), facing it, and looks in
 * kZoneWholeFrames frames. Stances lie around the centre every 30 deg, starting on the robot's
 * side (the shortest drive; from a stance already tried, the next one round): on known free
 * ground at kZoneWholeView_m, else on known free ground at kZoneWholeNear_m (a small table holds
 * no stance 1 m from a zone on it), else at kZoneWholeView_m on any cell not blocked. @returns true
 * once the zone has an extent; at most kZoneWholeViews stances reached a mission, and
 * kZoneWholeViews not reached a call (a stance off a table's edge stops the drive there). */
Result<bool> Executor::SeeZoneWhole(const std::string& color, const Position2& guess,
                                    const std::string& action) {
  std::vector<std::pair<double, Position2>> tried;  // distance from the centre, stance
  int unreached = 0;
  auto whole = [&] {
    const auto l = belief_.Label(color);
    return l && l->extent;
  };
  while (!whole() && zone_whole_views_ < kZoneWholeViews) {
    const auto seen = belief_.Label(color);
    const Position2 centre = seen ? seen->Center() : guess;
    const Position2 away = robot_.EstimatedPose().pose.translation() - centre;
    const double a0 = away.norm() > 1e-6 ? std::atan2(away.y(), away.x())
                                         : robot_.EstimatedPose().pose.yaw() + kPi;
    // known free ground at the full distance at any angle first, then at the nearer one (a
    // small table), then ground not yet seen at the full distance: a nearer stance only on
    // ground known to hold it, not a guess
    std::optional<Position2> free, standable;
    for (const double d : {kZoneWholeView_m, kZoneWholeNear_m}) {
      for (int k = 0; k < 12 && !free; ++k) {
        // 0, +30, -30, +60, -60, ... 180 deg from the robot's side
        const int step = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
        const double a = a0 + DegToRad(30.0 * step);
        const Position2 v = centre + d * Position2(std::cos(a), std::sin(a));
        if (std::any_of(tried.begin(), tried.end(), [&](const std::pair<double, Position2>& t) {
              return t.first == d && (t.second - v).norm() < 0.15;
            }))
          continue;
        if (IsFree(v))
          free = v;
        else if (!standable && d == kZoneWholeView_m && IsStandable(v))
          standable = v;
      }
      if (free) break;
    }
    const std::optional<Position2> view = free ? free : standable;
    if (!view || unreached >= kZoneWholeViews) break;
    const double dist = (*view - centre).norm();
    tried.emplace_back(free && dist < kZoneWholeView_m - 1e-6 ? kZoneWholeNear_m : kZoneWholeView_m,
                       *view);
    Confirm(ConfirmKind::kSeeZoneWhole,
            fmt::format("no complete sighting of the {} zone (within the camera's {:.1f} m "
                        "minimum range): look at it from {:.2f}, {:.2f}, {:.2f} m from its "
                        "estimated centre {:.2f}, {:.2f}",
                        color, kZoneBlind_m, view->x(), view->y(), dist, centre.x(), centre.y()));
    const Position2 to = centre - *view;
    RAMPART_ASSIGN_OR_END(const Reach drove,
                          DriveTo(*view, 0.05, std::atan2(to.y(), to.x()), action));
    if (drove != Reach::kArrived) {
      ++unreached;
      Emit("note", fmt::format("the stance {:.2f}, {:.2f} was not reached", view->x(), view->y()));
      continue;
    }
    ++zone_whole_views_;
    for (int f = 0; f < kZoneWholeFrames; ++f) Observe();
  }
  const auto l = belief_.Label(color);
  if (!l || !l->extent) return false;
  Emit("perception",
       fmt::format("{} zone seen whole: centre {:.2f}, {:.2f}, extent {:.2f} x {:.2f} m", color,
                   l->Center().x(), l->Center().y(), l->extent->Size().x(), l->extent->Size().y()),
       "detected");
  return true;
}

/** Drives into the zone: to its centre as estimated from its perceived extent, first stopping
 * kZoneViewpoint_m before it (facing it) to see it from nearer when it is far, re-estimating
 * the centre on every round. */
Result<Executor::Reach> Executor::ApproachZone(const TaskGoal& g) {
  Reach r = Reach::kNoPath;
  // no extent, no goal test: the zone is seen whole from further back first
  if (const auto l = belief_.Label(g.color); l && !l->extent && zone_whole_views_ < kZoneWholeViews)
    RAMPART_RETURN_IF_ENDED(SeeZoneWhole(g.color, l->Center(), g.action));
  for (int leg = 0; leg < 4; ++leg) {
    const auto l = belief_.Label(g.color);
    if (!l)
      return End(Outcome::kFailed, EndReason::kGoalUnknown, "the goal is not known", "perception");
    const Position2 here = robot_.EstimatedPose().pose.translation();
    const Position2 centre = l->Center();
    // a zone the downward camera sees whole lies before the robot, not under it
    if (ConfirmZone(g, *l)) continue;
    if (InsideZone(*l, here, ZoneMargin(*l))) return Reach::kArrived;
    // not there yet: the controller may have moved on (after the viewpoint's look, a leg driven)
    RAMPART_RETURN_IF_ENDED(Checkpoint("go_to: before a drive leg"));
    const Position2 to = centre - here;
    const Position2 view = centre - kZoneViewpoint_m * to.normalized();
    if (to.norm() > kZoneViewpoint_m + 0.2 && !viewed_.count(g.color) && IsFree(view)) {
      viewed_.insert(g.color);  // once per zone: later legs re-estimate on the way
      RAMPART_ASSIGN_OR_END(r, DriveTo(view, 0.08, std::atan2(to.y(), to.x()), g.action));
      if (r != Reach::kArrived) return r;
      Observe();
      Observe();
      const auto seen = belief_.Label(g.color);
      Emit(
          "perception",
          fmt::format("{} zone re-estimated from {:.2f} m: centre {:.2f}, {:.2f}{}", g.color,
                      kZoneViewpoint_m, seen->Center().x(), seen->Center().y(),
                      seen->extent ? fmt::format(", extent {:.2f} x {:.2f} m",
                                                 seen->extent->Size().x(), seen->extent->Size().y())
                                   : std::string()),
          "detected");
      continue;
    }
    // to the centre itself, not within the margin of it: the zone's estimate and the robot's
    // own err by centimetres, and each one spent stopping short is lost to them
    const double tol = l->extent ? 0.015 : 0.05;
    RAMPART_ASSIGN_OR_END(r, DriveTo(centre, tol, std::nullopt, g.action));
    if (r == Reach::kNoPath) {
      const map::ElevationMap m = WorkingMap();
      const NavGrid grid = Grid(m);
      auto cls = [&](const Position2& p) {
        const auto i = m.IndexAt(p);
        if (!i) return "outside the map";
        const NavCell c = grid.At(i->x(), i->y());
        return c == NavCell::kFree ? "free" : c == NavCell::kUnknown ? "unknown" : "blocked";
      };
      Emit("note", fmt::format("no path from {:.2f}, {:.2f} ({}) to the zone's centre {:.2f}, "
                               "{:.2f} ({})",
                               here.x(), here.y(), cls(here), centre.x(), centre.y(), cls(centre)));
      // the robot's own cell blocked (an edge felt beside it, or a piece: the planner clears only
      // 6 cm round its start): no path starts from it, whatever the zone; onto free ground first
      if (cls(here) == std::string("blocked")) {
        RAMPART_ASSIGN_OR_END(const bool stepped,
                              StepOntoFreeGround(grid, here, g.color + " zone", g.action));
        if (stepped) {
          // from the free ground, with the look around's cells known, a stance that sees the
          // zone whole may be free now
          if (const auto z = belief_.Label(g.color); z && !z->extent)
            RAMPART_RETURN_IF_ENDED(SeeZoneWhole(g.color, z->Center(), g.action));
          continue;
        }
      }
      // the centre's cell may be blocked on the map (a noisy height seen from afar): any
      // reachable point inside the zone (its extent less the margin) does, nearest the centre
      if (l->extent) {
        const double mg = ZoneMargin(*l) + 0.01;
        std::optional<Position2> best;
        for (double x = l->extent->min.x() + mg; x <= l->extent->max.x() - mg; x += 0.02) {
          for (double y = l->extent->min.y() + mg; y <= l->extent->max.y() - mg; y += 0.02) {
            const Position2 q(x, y);
            const auto i = m.IndexAt(q);
            if (!i || grid.At(i->x(), i->y()) == NavCell::kBlocked) continue;
            if (!best || (q - centre).norm() < (*best - centre).norm()) best = q;
          }
        }
        if (best) {
          Emit("note", fmt::format("driving to {:.2f}, {:.2f} inside the zone instead", best->x(),
                                   best->y()));
          RAMPART_ASSIGN_OR_END(r, DriveTo(*best, 0.02, std::nullopt, g.action));
        }
        if ((!best || r == Reach::kNoPath) && options_.recovery && crossed_bridge_ &&
            (ZoneWithinBlindReach(*l, here, robot_.EstimatedPose().z_m, kZoneBlind_m,
                                  kZoneLevel_m) ||
             (goal_in_robots_region_ && (centre - here).norm() <= kZoneBlind_m)) &&
            cls(here) == std::string("free") &&
            Recover(RecoveryKind::kStraightToZone,
                    fmt::format("no way into the {} zone on the map, its centre {:.2f} m "
                                "away on the robot's level: the cells between were seen "
                                "from afar and no frame from here sees them again; "
                                "drive straight into it",
                                g.color, (centre - here).norm()))) {
          // recovery: across a bridge, the way into the zone blocked on the map (a frame fused
          // from the other table with its pose off by degrees leaves the far table's cells
          // centimetres off, in the lines its rows landed on, and the fusion keeps them against
          // later frames) while the zone lies nearer than the camera's minimum range, so no
          // frame from here sees those cells again: the wheels stop at a drop, as anywhere
          RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", g.action));
          DriveAlongPath cmd;
          cmd.waypoints = {centre};
          RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(cmd, "drive", g.action));
          if (!st.succeeded() && st.failure == FailureReason::kDropAhead) FeelEdge(false);
          Observe();
          continue;
        }
      }
    }
    if (r != Reach::kArrived) return r;
  }
  const auto l = belief_.Label(g.color);
  if (l && InsideZone(*l, robot_.EstimatedPose().pose.translation(), ZoneMargin(*l)))
    return Reach::kArrived;
  if (r == Reach::kArrived) {
    return End(Outcome::kFailed, EndReason::kNotInZone,
               fmt::format("the robot reached the {} zone's estimated centre but is not inside its "
                           "perceived extent{}",
                           g.color, l && l->extent ? "" : " (no complete sighting of the zone)"),
               "perception");
  }
  return r;
}

/** The paper's decision loop for go_to (§III-C): the action resolved against the design library
 * in the environment the robot's map shows now. The map is characterized towards the goal
 * @p goal. When the robot's region and the goal's differ, the way between them is the
 * environment of the feature that links them (a gap of its width, a ledge of its height), and
 * going on needs the property that traverses it (cross, climb): a behaviour of the current
 * configuration, else a reconfiguration to one (a ledge the Proboscis climbs), else
 * augmentation (ChooseAndBuild: a structure chosen by the materials, the configuration and the
 * distance, built there and used; with no feature between them, a structure onto a platform
 * nearer the goal). When they are one region on the map, or either is not on the map yet, the
 * environment is flat and the robot drives. Before the first drive (@p stopped false) that is
 * the whole decision; after a drive stopped short (@p stopped: an edge felt, no path), the
 * augmentation planner is asked whatever the regions, and its reason is the why. */
Result<Executor::WayResolution> Executor::ResolveWay(const TaskGoal& g, const Position2& goal,
                                                     const std::string& caption, bool stopped) {
  WayResolution out;
  out.snap = Characterize(caption, goal);
  const CharacterizationSnapshot& s = result_.characterizations[out.snap];
  const bool apart = s.robot_region != terrain::kNoRegion && s.goal_region != terrain::kNoRegion &&
                     s.robot_region != s.goal_region;
  if (apart) {
    // the feature between the two regions
    const characterize::Template* kind = nullptr;
    const characterize::Feature* link = nullptr;
    for (const characterize::FeatureGroup& group : s.result.groups) {
      const characterize::Feature& f = s.result.features[group.members.front()];
      const characterize::Template& t = setup_.templates[f.template_index];
      if (FeatureLeads(f, t.kind, s.robot_region, s.goal_region)) {
        kind = &t;
        link = &f;
        break;
      }
    }
    if (link) {
      const library::Environment env = kind->kind == "gap"
                                           ? Env("gap", "width_m", FeatureSize(link->template_name))
                                           : Env("ledge", "height_m",
                                                 s.regions.regions[s.goal_region].height_m -
                                                     s.regions.regions[s.robot_region].height_m);
      const library::Resolution r = setup_.library.Resolve(
          configuration_, Requirement(kind->kind == "gap" ? "cross" : "climb"), env);
      Emit("note", fmt::format("resolve {}: {} between the robot's region {} and the goal's {}: {}",
                               g.action, env.ToString(), s.robot_region, s.goal_region,
                               r.kind == library::Resolution::Kind::kBehaviour
                                   ? fmt::format("behaviour {} ({})", r.behaviour->name,
                                                 r.behaviour->configuration)
                               : r.kind == library::Resolution::Kind::kReconfigure
                                   ? fmt::format("reconfigure to {} for {}",
                                                 r.behaviour->configuration, r.behaviour->name)
                                   : "no behaviour and no reconfiguration traverse it: augment"));
    } else {
      Emit("note", fmt::format("resolve {}: no feature links the robot's region {} to the goal's "
                               "{}: a structure towards it, else drive",
                               g.action, s.robot_region, s.goal_region));
    }
  } else {
    Emit("note", fmt::format("resolve {}: {}: drive (flat)", g.action,
                             s.robot_region != terrain::kNoRegion && s.robot_region == s.goal_region
                                 ? "the goal lies in the robot's region on the map"
                                 : "the robot's or the goal's region is not on the map yet"));
    if (!stopped) return out;
  }
  goal_color_ = g.color;
  RAMPART_ASSIGN_OR_END(out.built, ChooseAndBuild(out.snap, goal, &out.why));
  goal_color_.reset();
  return out;
}

MaybeEnd Executor::Visit(const TaskGoal& g) {
  if (!belief_.Label(g.color))
    return End(Outcome::kFailed, EndReason::kGoalUnknown, "the goal is not known", "perception");
  int stops = 0;
  bool resolve = true;  // the way is resolved on the map before the first drive and after a build
  for (int round = 0; round < 8; ++round) {
    // a structure placed for the way is the way (the belief joins its regions)
    RAMPART_ASSIGN_OR_END(const bool crossed, UseJoinedWay(g.action, g.color));
    if (resolve || crossed) {
      resolve = false;
      RAMPART_ASSIGN_OR_END(
          const WayResolution w,
          ResolveWay(g, belief_.Label(g.color)->Center(),
                     fmt::format("t = {:.0f} s: {} resolved on the map", robot_.Now(), g.action),
                     /*stopped=*/false));
      if (w.built) {
        resolve = true;
        continue;
      }
    }
    RAMPART_ASSIGN_OR_END(const Reach r, ApproachZone(g));
    if (r == Reach::kArrived) return {};
    if (r == Reach::kStopped) ++stops;
    const Position2 goal = belief_.Label(g.color)->Center();
    // the way is not driveable: is there a feature a structure could augment?
    RAMPART_RETURN_IF_ENDED(LookAround(8));
    RAMPART_RETURN_IF_ENDED(Checkpoint("go_to: looked around where the way is blocked"));
    RAMPART_ASSIGN_OR_END(
        const WayResolution w,
        ResolveWay(g, goal,
                   fmt::format("t = {:.0f} s: the way to the goal is blocked", robot_.Now()),
                   /*stopped=*/true));
    const int snap = w.snap;
    const NoPlan& why = w.why;
    if (w.built) {
      resolve = true;
      continue;
    }
    Emit("note", "no augmentation possible yet: " + why.text);
    // the characterization puts the zone on the robot's level, whatever height the frames that
    // saw it from afar gave it (a frame's pitch error raises a far label by centimetres); or,
    // across a bridge, the robot stands in a known region and the zone's cells lie in none (the
    // same frames left them blocked): the belief joined the robot's region to the goal's when
    // the bridge was placed, and the robot crossed into it
    goal_in_robots_region_ = why.why == NoPlan::Why::kSameRegion ||
                             (why.why == NoPlan::Why::kRegionUnknown && crossed_bridge_ &&
                              result_.characterizations[snap].robot_region != terrain::kNoRegion);
    if (goal_in_robots_region_ && CanRecover(RecoveryKind::kStraightToZone) &&
        same_region_approaches_ < 1) {
      ++same_region_approaches_;  // approach once more from here, now on the zone's level
      continue;
    }
    RAMPART_ASSIGN_OR_END(const bool recalibrated, RecalibrateCamera(snap, goal, g.color));
    if (recalibrated) continue;
    if (why.NoFeatureSeen() &&
        Recover(RecoveryKind::kReperceive,
                "no feature where the way is blocked: look at it again from further back")) {
      RAMPART_RETURN_IF_ENDED(Reperceive(goal));
      continue;
    }
    if (why.NoFeatureSeen() &&
        Recover(RecoveryKind::kFreshMap,
                "still no feature on the map (frames of wrong poses may have blurred the "
                "edges): characterize a map of fresh frames alone")) {
      RAMPART_ASSIGN_OR_END(const int fs, FreshCharacterization(goal));
      NoPlan fresh_why;
      goal_color_ = g.color;
      bool fresh_built = false;
      if (fs >= 0) {
        RAMPART_ASSIGN_OR_END(fresh_built, ChooseAndBuild(fs, goal, &fresh_why));
      }
      goal_color_.reset();
      if (fresh_built) continue;
      if (fs >= 0) Emit("note", "nothing to build on the fresh map either: " + fresh_why.text);
      continue;
    }
    if (belief_.pieces().size() < belief_.known_tags().size() &&
        Recover(RecoveryKind::kSearchMaterial,
                fmt::format("{} of the robot's {} pieces unseen: look at the seen ones from all "
                            "sides (an unseen piece may lie beside one, its tag hidden)",
                            belief_.known_tags().size() - belief_.pieces().size(),
                            belief_.known_tags().size()))) {
      RAMPART_RETURN_IF_ENDED(CircleKnownPieces());
      continue;
    }
    if (belief_.pieces().size() < belief_.known_tags().size() && explored_for_material_ < 2) {
      // some of the robot's own pieces are unseen: look for them, then decide again
      ++explored_for_material_;
      RAMPART_RETURN_IF_ENDED(FindMaterial(/*all=*/true));
      continue;
    }
    if (r == Reach::kNoPath || stops >= 3 || round >= 7) {
      return End(Outcome::kCannotComplete, EndReason::kGoalUnreachable,
                 fmt::format("the goal cannot be reached: {}", why.text));
    }
  }
  return End(Outcome::kCannotComplete, EndReason::kGoalUnreachable,
             "the goal cannot be reached: no driveable way and no structure helps");
}

}  // namespace rampart::planner::internal
