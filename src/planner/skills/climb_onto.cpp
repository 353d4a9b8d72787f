/** @file
 * The mission executor's skill climb_onto.
 */
#include "planner/drawer_shadow_internal.hpp"
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** How many feature groups of a ledge template the characterization @p s found from the robot's
 * region up to the goal's (a ledge is climbed from its bottom: first end in the robot's region).
 * None when either region is unknown or they are one region. */
int Executor::LedgeFeaturesToGoal(const CharacterizationSnapshot& s) const {
  if (s.robot_region == terrain::kNoRegion || s.goal_region == terrain::kNoRegion ||
      s.robot_region == s.goal_region)
    return 0;
  int n = 0;
  for (const characterize::FeatureGroup& group : s.result.groups) {
    const characterize::Feature& f = s.result.features[group.members.front()];
    const std::string& kind = setup_.templates[f.template_index].kind;
    if (kind == "ledge" && FeatureLeads(f, kind, s.robot_region, s.goal_region)) ++n;
  }
  return n;
}

/** climb_onto drawer N: the top of its contents, before the drawers' front by half the pull,
 * is the goal. An action no configuration can do there (library: climb in a ledge of the
 * measured height) is augmented with a ramp: characterize, choose, build, climb (paper §V-A).
 */
MaybeEnd Executor::ClimbOnto(const std::string& action, const library::ActionRequirement& req,
                             const BoundObject& drawer) {
  RAMPART_ASSIGN_OR_END(const SeenLabel l, DrawerLabel(action));
  const auto it = opened_.find(drawer.drawer);
  if (it == opened_.end())
    return End(Outcome::kCannotComplete, EndReason::kDrawerNotOpened,
               fmt::format("{}: drawer {} was never opened, so there is nothing to climb onto",
                           action, drawer.drawer));
  const Position2 dir = TowardLabel(l);
  Position2 goal = l.position.head<2>() - (it->second / 2 + 0.02) * dir;
  ledge_pull_ = it->second;
  // the open drawer is nearer than the camera's 0.6 m minimum range: back off to see it
  const Position2 view = l.position.head<2>() - kDrawerView_m * dir;
  RAMPART_ASSIGN_OR_END(const Reach drove,
                        DriveTo(view, 0.06, std::atan2(dir.y(), dir.x()), action));
  if (drove == Reach::kArrived) {
    Observe();
    Observe();
    // the landmark as this map sees it (fresh frames, not the mean of every sighting since the
    // start): the label and the fronts' normal, against which a later drift shows
    ledge_ref_ = SightDrawers(l.position);
    if (ledge_ref_) {
      drawer_normal_ = Position2(std::cos(ledge_ref_->front_yaw), std::sin(ledge_ref_->front_yaw));
      normal_at_ref_ = drawer_normal_;
      Emit("perception",
           fmt::format("drawers' front seen: label at {:.3f}, {:.3f}, fronts facing {:.1f} deg",
                       ledge_ref_->label.x(), ledge_ref_->label.y(),
                       RadToDeg(ledge_ref_->front_yaw)),
           "detected");
    }
    RAMPART_RETURN_IF_ENDED(Checkpoint("climb_onto: the open drawer looked at"));
  }
  // recovery (relook_drawer) may add two rounds of fresh looks before concluding
  const int kRounds = options_.recovery ? 7 : 5;
  int fresh = -1;  // a characterization of a second look's fresh frames
  for (int round = 0; round < kRounds; ++round) {
    int snap = fresh;
    fresh = -1;
    if (snap < 0) {
      RAMPART_RETURN_IF_ENDED(LookAround(8));
      RAMPART_RETURN_IF_ENDED(Checkpoint("climb_onto: looked around before choosing the way up"));
      FillDrawerShadow(l, dir);
      snap =
          Characterize(fmt::format("t = {:.0f} s: drawer {} is open; can the robot climb onto it?",
                                   robot_.Now(), drawer.drawer),
                       goal);
    }
    const CharacterizationSnapshot& s = result_.characterizations[snap];
    RAMPART_ASSIGN_OR_END(const SeenLabel label, DrawerLabel(action));
    ledge_landmark_ = label.position;
    // what the drawer holds: the top of its inside above the robot's ground
    double rise = 0;
    if (s.goal_region >= 0 && s.robot_region >= 0)
      rise = s.regions.regions[s.goal_region].height_m - s.regions.regions[s.robot_region].height_m;
    if (s.goal_region < 0 && second_looks_ < 2 && round < kRounds - 1) {
      // the contents fall in no region of the map (a row of cells the camera missed at a
      // grazing angle splits them, and the footprint's erosion leaves too little): a second
      // look from another distance before concluding (always on: how a map is read, not
      // recovery from a fault)
      RAMPART_ASSIGN_OR_END(fresh, SecondLook(l, dir, second_looks_++, &goal));
      continue;
    }
    // the paper's test (§V-A): the drawer holds a ledge when characterization finds a ledge
    // feature from the robot's region up to its inside. Without one, a region a block's height
    // (the lowest ramp's) or more above the floor is a map to read again, not an answer: it
    // goes on as a ledge would (the search for material, the choice, whose failure names the
    // missing feature, and the next round's fresh look: the frames fused so far may blur the
    // edge between them), and at the last round the choice's reason is the verdict
    const int ledges = LedgeFeaturesToGoal(s);
    const bool rise_unmatched = s.goal_region >= 0 && s.goal_region != s.robot_region &&
                                rise >= kBlockSide_m && ledges == 0;
    if (rise_unmatched)
      Emit("perception",
           fmt::format("drawer {}'s inside is a region {:.2f} m above the floor, but no ledge "
                       "feature links the floor to it on this map",
                       drawer.drawer, rise));
    const bool no_ledge = ledges == 0 && !rise_unmatched;
    if (no_ledge && earlier_ledge_ && round < kRounds - 1 &&
        belief_.pieces().size() > earlier_ledge_->pieces &&
        Recover(RecoveryKind::kEarlierLedge,
                fmt::format("drawer {}'s inside {} on this map, but the map of t = {:.0f} s "
                            "showed its ledge ({:.2f} m up) when pieces were missing; {} of "
                            "them are seen now: choose on that map",
                            drawer.drawer, s.goal_region < 0 ? "is in no region" : "makes no ledge",
                            result_.characterizations[earlier_ledge_->snap].t_s,
                            earlier_ledge_->rise, belief_.pieces().size()))) {
      // recovery: a map that showed the ledge was set aside only for want of material, which
      // has been found since; a later map that misses the drawer (frames fused minutes apart
      // smear it, or its top is a region by one cell only) does not close it
      fresh = earlier_ledge_->snap;
      goal = earlier_ledge_->goal;
      ledge_ref_ = earlier_ledge_->ref;
      drawer_normal_ = earlier_ledge_->normal;
      normal_at_ref_ = earlier_ledge_->normal_at_ref;
      relocalized_label_ = earlier_ledge_->relocalized_label;
      continue;
    }
    if (no_ledge && round < kRounds - 1 &&
        Recover(RecoveryKind::kRelookDrawer,
                fmt::format("drawer {}'s inside {} on this map ({:.2f} m above the floor): look "
                            "at it again in fresh frames from {:.2f} m before the label before "
                            "concluding",
                            drawer.drawer, s.goal_region < 0 ? "is in no region" : "makes no ledge",
                            rise, kSecondLook_m[budget_.Taken(RecoveryKind::kRelookDrawer) % 2]))) {
      // recovery: frames fused minutes apart (the estimate drifting between, looking for
      // material) smear the drawer into the floor's region; one fresh look may not show it
      RAMPART_ASSIGN_OR_END(
          fresh, SecondLook(l, dir, (budget_.Taken(RecoveryKind::kRelookDrawer) - 1) % 2, &goal,
                            kDrawerRegionArea_m2));
      continue;
    }
    if (no_ledge) {
      return End(Outcome::kCannotComplete, EndReason::kNoLedge,
                 fmt::format("no ledge feature: characterization finds none from the floor up to "
                             "drawer {}'s inside ({}), so it holds nothing to climb onto",
                             drawer.drawer,
                             s.goal_region < 0 ? "no region there on the map"
                             : s.goal_region == s.robot_region
                                 ? "one region with the floor"
                                 : fmt::format("a region {:.2f} m above the floor", rise)));
    }
    // can a configuration climb it unaided?
    const library::ActionRequirement here =
        library::DesignLibrary::InEnvironment(req, Env("ledge", "height_m", rise));
    const bool unaided =
        setup_.library.Resolve(configuration_, here).kind != library::Resolution::Kind::kNone;
    if (unaided) {
      // the library climbs it: Choose finds the ledge and ChooseAndBuild climbs it unaided
      Emit("note", fmt::format("a configuration climbs drawer {} unaided ({})", drawer.drawer,
                               here.environment.ToString()));
    } else {
      Emit("note", fmt::format("no configuration climbs drawer {} ({}): augment", drawer.drawer,
                               here.environment.ToString()));
    }
    if (!unaided && Available(PieceKind::kWedge) + Available(PieceKind::kBlock) == 0)
      RAMPART_RETURN_IF_ENDED(FindMaterial());
    NoPlan why;
    climb_yaw_ = std::atan2(dir.y(), dir.x());
    if (drawer_normal_) climb_yaw_ = std::atan2(drawer_normal_->y(), drawer_normal_->x());
    RAMPART_ASSIGN_OR_END(const bool built, ChooseAndBuild(snap, goal, &why));
    climb_yaw_.reset();
    if (built) {
      // the ramp placed joins the floor to the drawer's inside: climbed over it
      RAMPART_ASSIGN_OR_END(const bool climbed, UseJoinedWay(action, std::nullopt));
      (void)climbed;  // false: the library climbed the ledge unaided (ClimbUnaided)
      return {};
    }
    Emit("note", "no augmentation possible yet: " + why.text);
    // this map shows the ledge: kept for recovery (earlier_ledge) should a later one miss it
    // after the missing pieces are found
    earlier_ledge_ =
        EarlierLedge{snap,       goal,           rise,           belief_.pieces().size(),
                     ledge_ref_, drawer_normal_, normal_at_ref_, relocalized_label_};
    if (round == kRounds - 1)
      return End(Outcome::kCannotComplete, EndReason::kNoAugmentation,
                 fmt::format("{}: {}", action, why.text));
    // some of the robot's own pieces are unseen (the ramp's other wedge): look for them all
    // before deciding again
    if (belief_.pieces().size() < belief_.known_tags().size()) {
      RAMPART_RETURN_IF_ENDED(CircleKnownPieces());
      RAMPART_RETURN_IF_ENDED(FindMaterial(/*all=*/true));
    }
  }
  return {};
}

/** Perception step (the normal loop): the open drawer's inside hidden behind its front panel
 * from the camera (FillPanelShadow, drawer_shadow_internal.hpp) is taken at the height of the
 * contents seen beyond it, so that a shallow drawer's contents make a region. Across 0.30 m
 * either side of the label (as ForgetSwept), from 0.10 m beyond the pull. */
void Executor::FillDrawerShadow(const SeenLabel& l, const Position2& dir) {
  if (!belief_.last_front_origin() || ledge_pull_ <= 0) return;
  const Position2 n = drawer_normal_.value_or(dir);  // into the desk
  const Position2 label = relocalized_label_.value_or(l.position.head<2>());
  const Pose2 fronts(label, std::atan2(-n.y(), -n.x()));
  const int filled = FillPanelShadow(belief_.mutable_map(), fronts, robot_.EstimatedPose().z_m,
                                     *belief_.last_front_origin(), ledge_pull_ + 0.10, 0.30);
  if (filled > 0) {
    Emit("perception",
         fmt::format("the open drawer's inside hidden behind its front panel from the camera "
                     "taken at the height seen beyond it: {} cells",
                     filled),
         "map_fused");
  }
}

/** A second look at an open drawer whose contents fell in no region of the map: from
 * kSecondLook_m[round] before the label (farther than the first view: the cells a grazing ray
 * missed are seen at another angle, and the open drawer's near end is well beyond the camera's
 * 0.6 m minimum range), square to the fronts. Its six front frames
 * are characterized alone first (a map of fresh frames and the robot's footprint: frames fused
 * minutes apart with the estimate's drift between smear the drawer until the map's rule for
 * cells seen at two heights leaves it unknown); when the contents are a region there, that
 * characterization is used, else the frames are fused into the belief as well. Recovery
 * (`relook_drawer`) passes @p min_region_area_m2 (kDrawerRegionArea_m2): the drawer's top is
 * barely a region by the terrain's default.
 * @returns the fresh characterization's index when the goal is in a region of it, else -1. */
Result<int> Executor::SecondLook(const SeenLabel& l, const Position2& dir, int round,
                                 Position2* goal, std::optional<double> min_region_area_m2) {
  const Position2 n = drawer_normal_.value_or(dir);
  const double back = kSecondLook_m[std::min(round, 1)];
  Emit("perception",
       fmt::format("the open drawer's contents fall in no region of the map: a second look "
                   "from {:.2f} m before the label",
                   back),
       "detected");
  const Position2 label = relocalized_label_.value_or(l.position.head<2>());
  const Position2 view = label - back * n;
  RAMPART_ASSIGN_OR_END(const Reach drove,
                        DriveTo(view, 0.05, std::atan2(n.y(), n.x()), "look again"));
  if (drove != Reach::kArrived) {
    for (int k = 0; k < 5; ++k) Observe();
    return -1;
  }
  // the drawers as they appear now (the estimate may have drifted since they were mapped): the
  // goal on the fresh map is in front of the fronts seen now, and they are the reference the
  // ledge found on that map is relocalized against later
  const std::optional<DrawerSighting> now =
      SightDrawers(Eigen::Vector3d(label.x(), label.y(), l.position.z()));
  if (!now) {
    for (int k = 0; k < 5; ++k) Observe();
    return -1;
  }
  const Position2 fresh_goal =
      DrawerEdge(now->front_point, now->front_yaw, ledge_pull_ / 2 + 0.02, now->label)
          .translation();
  map::ElevationMap fresh = FreshFrontMap(6, /*own_ground=*/true);
  const int snap = Characterize(
      fmt::format("t = {:.0f} s: the open drawer seen again in 6 fresh frames alone from "
                  "{:.2f} m",
                  robot_.Now(), back),
      fresh_goal, &fresh, min_region_area_m2);
  for (int k = 0; k < 5; ++k) Observe();
  const CharacterizationSnapshot& fs = result_.characterizations[snap];
  if (fs.goal_region < 0 || fs.goal_region == fs.robot_region) return -1;
  *goal = fresh_goal;
  ledge_ref_ = now;
  drawer_normal_ = Position2(std::cos(now->front_yaw), std::sin(now->front_yaw));
  normal_at_ref_ = drawer_normal_;
  relocalized_label_.reset();
  return snap;
}

}  // namespace rampart::planner::internal
