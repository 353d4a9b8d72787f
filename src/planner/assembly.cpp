/** @file
 * The mission executor's assembly executor: the structure built, carried, placed and used.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

namespace {

std::string StepText(const AssemblyPlanRun& run, const std::vector<int>& tags) {
  const std::optional<library::AssemblyStep> st = run.Current();
  if (!st) return "complete";
  return fmt::format("{} piece {}", st->action, tags[static_cast<std::size_t>(st->piece)]);
}

}  // namespace

AssemblyPlanRun Executor::StartAssemblyPlan(const Design& d, std::size_t si) {
  AssemblyPlanRun run(d.structure);
  BuiltStructure& b = result_.structures[si];
  b.assembly_plan = static_cast<int>(result_.assembly_plans.size());
  AssemblyPlanLog& log = result_.assembly_plans.emplace_back();
  log.structure = static_cast<int>(si);
  log.spec = run.spec();
  log.strategy = run.strategy();
  log.states.emplace_back(robot_.Now(), run.state());
  Emit("assembly_plan",
       fmt::format("assembly plan of {} ({} states): state {}: {}", d.name,
                   run.strategy().states.size(), run.state(), StepText(run, b.tags)),
       d.name, "started", "", run.state());
  return run;
}

void Executor::AssemblyStepDone(AssemblyPlanRun& run, const Design& d, std::size_t si,
                                const std::string& action, std::size_t k, const std::string& how) {
  const std::optional<library::AssemblyStep> at = run.Current();
  RAMPART_DEMAND(at && at->action == action && static_cast<std::size_t>(at->piece) == k,
                 "the assembly plan of {} is not at {} of slot {}", d.name, action, k);
  run.Done();
  const BuiltStructure& b = result_.structures[si];
  AssemblyPlanLog& log = result_.assembly_plans[static_cast<std::size_t>(b.assembly_plan)];
  log.states.emplace_back(robot_.Now(), run.state());
  log.complete = !run.Current();
  Emit("assembly_plan",
       fmt::format("assembly plan of {}: {} piece {} done ({}); state {}: {}", d.name, action,
                   b.tags[k], how, run.state(), StepText(run, b.tags)),
       d.name, log.complete ? "complete" : "step", action, run.state());
}

MaybeEnd Executor::Build(Plan& plan, int snap, const Position2& goal) {
  const Design& d = *plan.design;
  BuiltStructure built;
  built.design = d.name;
  built.kind = d.kind;
  built.feature = result_.characterizations[snap].result.features[plan.feature].template_name;
  built.characterization = snap;
  built.feature_index = plan.feature;
  built.tags = plan.tags;
  built.pose = plan.pose;
  built.t_decided_s = robot_.Now();
  std::vector<std::string> names;
  for (std::size_t k = 0; k < d.pieces.size(); ++k)
    names.push_back(fmt::format("{} {}", PieceKindName(d.pieces[k].kind), plan.tags[k]));
  MissionEvent decision{
      robot_.Now(),
      "structure_decision",
      fmt::format("build {} from {} across {} at {} (score {:.2f}; goal {:.2f} m from it)", d.name,
                  fmt::join(names, ", "), built.feature, plan.pose.ToString(), plan.score,
                  (plan.pose.translation() - goal).norm()),
      d.name,
      "decided",
      built.feature,
      -1,
      snap,
      plan.feature,
      plan.tags};
  EmitEvent(decision);
  result_.structures.push_back(built);
  const std::size_t si = result_.structures.size() - 1;
  // the pieces may already stand assembled as the design (paper §V-A: the ramp was fetched
  // assembled): then only carry and place it
  RAMPART_RETURN_IF_ENDED(
      RelookPieces(d, plan.tags));  // recovery: a ramp fetched assembled but seen minutes apart
  const std::optional<Pose2> assembled = AssembledSite(d, plan.tags);
  // recovery: part of it may stand assembled (a piece of it moved): only the rest is placed
  std::optional<StandingSubset> partial = assembled ? std::nullopt : PartlyAssembled(d, plan.tags);
  if (partial) {
    std::vector<int> standing, stray;
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      const bool in =
          std::find(partial->slots.begin(), partial->slots.end(), k) != partial->slots.end();
      (in ? standing : stray).push_back(plan.tags[k]);
    }
    if (!Recover(RecoveryKind::kPartialAssembly,
                 fmt::format("pieces {} of the {} already stand as designed at {}; only {} to "
                             "set against them",
                             fmt::join(standing, ", "), d.name, partial->site.ToString(),
                             fmt::join(stray, ", "))))
      partial.reset();
  }
  if (!assembled)
    Emit("structure", fmt::format("assembly of {} started", d.name), d.name, "assembly_started");

  double x_min = 1e9;
  for (const Design::Piece& p : d.pieces) x_min = std::min(x_min, p.pose.x());
  // the assembly site: 0.4 m behind the feature (the authors' mission code drove to a point
  // 0.4 m behind it), on the robot's side
  // (Choose checked that there is one; the map may have grown since)
  std::string no_site;
  const std::optional<Pose2> chosen = assembled ? assembled
                                      : partial ? std::optional<Pose2>(partial->site)
                                                : ChooseSite(d, plan.pose, &no_site);
  if (!chosen) return End(Outcome::kCannotComplete, EndReason::kNoSite, no_site, "");
  // the site as the present estimate puts it: stance_drift moves it with the estimate's drift
  // the placed pieces show (PlaceCheck::drift)
  Pose2 site = *chosen;
  const bool single = d.pieces.size() == 1;
  std::map<int, Pose2> as_built;    // tag -> pose in the structure's frame
  std::map<int, Pose2> seen_built;  // the same, of the pieces truly seen (not estimated)
  std::vector<std::size_t> placed;  // slots placed so far
  std::set<int> seen_placed;        // tags re-perceived after their placement
  std::set<int> doubted;            // look_behind: tags whose joint could not be confirmed
  if (partial) {
    for (const std::size_t k : partial->slots) {
      placed.push_back(k);
      const auto it = belief_.pieces().find(plan.tags[k]);
      if (it != belief_.pieces().end() && it->second.sightings > 0 && !it->second.inferred)
        seen_placed.insert(plan.tags[k]);
    }
  }
  // the structure's assembly plan drives its construction (paper §III-C)
  AssemblyPlanRun assembly = StartAssemblyPlan(d, si);
  if (assembled) {
    Emit("structure", fmt::format("{} found already assembled at {}", d.name, site.ToString()),
         d.name, "assembled");
    for (std::optional<library::AssemblyStep> at = assembly.Current(); at; at = assembly.Current())
      AssemblyStepDone(assembly, d, si, at->action, static_cast<std::size_t>(at->piece),
                       "the structure stands assembled");
  } else if (!single) {
    // the structure's assembly plan orders the construction: each pickUp and place it names is
    // performed, confirmed by perception, and only then reported done (library: the pieces go
    // down lowest level first and, on a level, farthest first, so the robot never reaches over
    // what it placed)
    for (std::optional<library::AssemblyStep> at = assembly.Current(); at;
         at = assembly.Current()) {
      const auto k = static_cast<std::size_t>(at->piece);
      const std::string kind = ActionNoun(d.pieces[k].kind);
      if (std::find(placed.begin(), placed.end(), k) != placed.end()) {  // standing
        AssemblyStepDone(assembly, d, si, "pickUp" + kind, k, "it stands as designed");
        AssemblyStepDone(assembly, d, si, "place" + kind, k, "it stands as designed");
        continue;
      }
      const int tag = plan.tags[k];
      const Design::Piece& piece = d.pieces[k];
      bool joined_pair = false;  // recovery carry_joined: the piece carries its neighbour along
      for (int attempt = 0;; ++attempt) {
        const Pose2 stance = site * Pose2(piece.pose.x() - kStance_m, 0, 0);
        RAMPART_RETURN_IF_ENDED(PickUp(tag, "pickUp" + kind));
        // a piece picked up again (to place it again) is part of the place action
        if (attempt == 0) AssemblyStepDone(assembly, d, si, "pickUp" + kind, k, "picked up");
        const double picked_s = robot_.Now();
        // each piece goes against the neighbour actually placed, as the robot re-perceived it,
        // not against its planned slot: magnets join only faces that abut (§III-B)
        const std::optional<std::size_t> nb = PlacedNeighbour(d, k, placed);
        if (joined_pair && nb) {
          RAMPART_ASSIGN_OR_END(const PlaceCheck c,
                                PlaceJoinedPair(d, site, *nb, k, plan.tags, stance, kind));
          site = c.drift * site;
          if (c.landed) {
            placed.push_back(k);
            if (c.seen) seen_placed.insert(tag);
            break;
          }
          if (!Recover(RecoveryKind::kRetryPlace,
                       fmt::format("piece {} landed off its target; pick it up again", tag)) ||
              attempt >= options_.max_retries) {
            return End(Outcome::kFailed, EndReason::kPlacementOutOfTolerance,
                       fmt::format("piece {} could not be placed within tolerance", tag),
                       "hardware");
          }
          continue;
        }
        Pose2 target = site * Pose2(piece.pose.x() + 0.003 * piece.pose.x() / 0.08, piece.pose.y(),
                                    piece.pose.yaw());
        // a neighbour whose tag faces away was never seen: the joint cannot be checked, and a
        // piece that landed near it was likely pulled against it by the magnets (picking it up
        // again would lift both): it is only checked loosely against the target
        const bool checkable = nb && seen_placed.count(plan.tags[*nb]) > 0;
        // against an unseen neighbour (taken to be where it was sent, off by the arm's error)
        // the piece is sent flush, not with the magnets' 3 mm to spare: the middle of their
        // +-2 cm pull (a block sent 2.2 cm off an unseen far wedge did not join it, and the
        // bridge was lifted without that wedge)
        if (nb)
          target = AgainstNeighbour(d, site, *nb, plan.tags[*nb], k, false,
                                    checkable ? kMagnetSpare_m : 0.0);
        // recovery: an unseen neighbour covered by a piece seen standing on it (a block under
        // the upper wedge) is where that piece puts it: the joint is held to its tolerance
        // (a low wedge 3.2 cm short of the block, taken loosely, is beyond the magnets' pull)
        bool covered = false;
        if (options_.recovery && nb && !checkable) {
          std::vector<bool> seen;
          for (const int t : plan.tags) seen.push_back(seen_placed.count(t) > 0);
          covered = CoveredBySeen(RestsOn(d), *nb, placed, seen);
        }
        // held to the placement's own tolerance (kPlaceTol_m, 3 cm, within which any placed
        // piece is kept),
        // at the first placement only: a piece picked up again is taken loosely as before
        covered = covered && attempt == 0;
        const double tol_m = !nb         ? kPlaceTol_m
                             : checkable ? kJoinTol_m
                             : covered   ? kPlaceTol_m
                                         : kLooseTol_m;
        const double tol_rad = !nb ? kPlaceTolRad : checkable ? kJoinTolRad : kPlaceTolRad;
        const auto joint = [&]() -> std::optional<std::string> {
          if (!checkable || d.kind != "bridge") return std::nullopt;
          return JoinedNeighbour(d, site, *nb, plan.tags[*nb], k, tag,
                                 attempt == 0 ? 0.0 : picked_s);
        };
        // a piece picked up again from against its neighbour may carry it along (joined by the
        // magnets), and the pair is set down by its lowest tag: where this piece then lands
        // says nothing of the arm's error (with recovery; two such samples can turn the learnt
        // bias by 6 cm, and the pieces placed after by it fall short)
        const Learn learn = options_.recovery && nb && attempt > 0 ? Learn::kNever
                            : checkable                            ? Learn::kIfOff
                                                                   : Learn::kAlways;
        // the pieces placed and seen, seen again from the stance (RetargetAtStance), and every
        // piece placed, which the estimate's drift they show moves (stance_drift)
        const std::vector<int> anchors(seen_placed.begin(), seen_placed.end());
        std::vector<int> placed_tags;
        for (const std::size_t j : placed) placed_tags.push_back(plan.tags[j]);
        // a piece set on its neighbour (a block below it) joins it only within kStackTol_m:
        // no magnet pulls it over the block (they pull sideways, on the layer it rests on)
        const bool stacked = nb && RestsOn(d)[k] == static_cast<int>(*nb);
        // the neighbour as seen in the look after the release, if it was (PlaceAt); a block
        // under the piece is covered by it, and the pieces of its level seen in that look say
        // where it is (confirm_stack)
        const auto seen_target = [&]() -> std::optional<SameLookTarget> {
          if (!nb) return std::nullopt;
          const int tag_nb = plan.tags[*nb];
          const SeenPiece& n = belief_.pieces().at(tag_nb);
          if (n.sightings > 0 && !n.inferred && robot_.Now() - n.seen_s <= 0.5)
            return SameLookTarget{
                AgainstNeighbour(d, site, *nb, tag_nb, k, false, checkable ? kMagnetSpare_m : 0.0),
                stacked ? kStackTol_m : tol_m};
          if (!stacked || !checkable) return std::nullopt;
          const std::optional<Pose2> support = LayerSeenNow(d, site, *nb, placed, plan.tags);
          if (!support) return std::nullopt;
          const Pose2 was = n.pose;
          // the block's belief follows: a placement again is aimed at it as seen now
          belief_.mutable_pieces()[tag_nb].pose = *support;
          const Pose2 on = AgainstNeighbour(d, site, *nb, tag_nb, k, false, 0.0);
          const SeenPiece& p = belief_.pieces().at(tag);
          Confirm(ConfirmKind::kStack,
                  fmt::format("piece {} on block {}: the block, covered, is at {} as the pieces "
                              "of its level seen now put it ({:.3f} m from its last sighting); "
                              "the piece lies {:.3f} m from where the block puts it (within "
                              "{:.3f} m joins)",
                              tag, tag_nb, support->ToString(),
                              (support->translation() - was.translation()).norm(),
                              (p.pose.translation() - on.translation()).norm(), kStackTol_m));
          return SameLookTarget{on, kStackTol_m};
        };
        RAMPART_ASSIGN_OR_END(
            PlaceCheck c,
            PlaceAt(tag, target, stance, "place" + kind, {tag}, tol_m, tol_rad, learn, std::nullopt,
                    joint, anchors, seen_target,
                    stacked && checkable ? std::optional<int>(plan.tags[*nb]) : std::nullopt,
                    placed_tags));
        site = c.drift * site;
        if (covered && !c.landed && c.seen) {
          // recovery covered_joint: off the joint's tolerance but within the loose one, which
          // would have taken it; past the recovery cap it is taken so, as without recovery
          const Pose2 at = belief_.pieces().at(tag).pose;
          const double e = (at.translation() - target.translation()).norm();
          if (e <= kLooseTol_m &&
              std::abs(AngleDifference(at.yaw(), target.yaw())) <= kPlaceTolRad &&
              !Recover(RecoveryKind::kCoveredJoint,
                       fmt::format("piece {} landed {:.3f} m off its place against piece {}, "
                                   "whose tag piece {} standing on it covers: the joint did "
                                   "not close",
                                   tag, e, plan.tags[*nb], CoveringTag(d, *nb, plan.tags))))
            c.landed = true;
        }
        if (c.landed) {
          placed.push_back(k);
          if (c.seen) seen_placed.insert(tag);
          // recovery (look_behind, bridges): seen outside the magnets' pull from where the
          // unseen neighbour is believed (where the arm sent it), the joint to that neighbour
          // is in doubt: it is looked at after the lift if its tag is not in view
          if (options_.recovery && d.kind == "bridge" && nb && !checkable && c.seen &&
              !WithinMagnetsPull(
                  belief_.pieces().at(tag).pose, belief_.pieces().at(plan.tags[*nb]).pose,
                  (d.pieces[*nb].pose.Inverse() * d.pieces[k].pose).translation().norm(),
                  kJoinTol_m, kMagnetPullRad))
            doubted.insert(plan.tags[*nb]);
          // recovery (look_behind, bridges): a neighbour seen, but last before this piece was
          // fetched (no look since showed it: the carried piece hides it at the stance, the
          // piece set against it covers its tag after the release), or never seen since it
          // was placed (taken to be where the arm sent it), confirmed the joint only against
          // where the estimate put it before the fetch, off by the estimate's drift over the
          // fetch round trip (2-4 cm, several degrees), more than the magnets' 2 cm and 10 deg
          // pull
          if (options_.recovery && d.kind == "bridge" && nb && c.seen &&
              belief_.pieces().at(plan.tags[*nb]).seen_s < picked_s &&
              doubted.insert(plan.tags[*nb]).second)
            Emit("note",
                 checkable
                     ? fmt::format("piece {}'s joint to piece {} was judged against piece {}'s "
                                   "sighting of {:.0f} s before, from before the fetch: it "
                                   "is in doubt until the lift",
                                   tag, plan.tags[*nb], plan.tags[*nb],
                                   robot_.Now() - belief_.pieces().at(plan.tags[*nb]).seen_s)
                     : fmt::format("piece {}'s joint to piece {} was judged against where piece "
                                   "{} was sent, unseen since, from before the fetch: it is in "
                                   "doubt until the lift",
                                   tag, plan.tags[*nb], plan.tags[*nb]));
          if (nb && !checkable && c.seen) {
            // the unseen neighbour is where this piece, now seen, says it abuts
            SeenPiece& n = belief_.mutable_pieces()[plan.tags[*nb]];
            n.pose = AgainstNeighbour(d, site, k, tag, *nb, true);
            n.sightings = 0;
          }
          break;
        }
        if (c.seen && nb && attempt > 0)
          joined_pair = DraggedNeighbour(d, target, *nb, plan.tags[*nb], k, tag);
        // a piece that came to rest higher than the arm lifts from (a wedge on two blocks) is
        // not picked up again: the pick-up would fail, and where it lies is the best it gets
        if (c.seen && !WithinArmsLift(belief_.pieces().at(tag))) {
          Emit("note",
               fmt::format("piece {} landed off its target; its tag is seen {:.3f} m "
                           "above the robot's ground, higher than the arm lifts from: "
                           "it stays",
                           tag, belief_.pieces().at(tag).z_top_m - robot_.EstimatedPose().z_m));
          placed.push_back(k);
          seen_placed.insert(tag);
          break;
        }
        if (!PlaceAgain(attempt, tag)) {
          return End(Outcome::kFailed, EndReason::kPlacementOutOfTolerance,
                     fmt::format("piece {} could not be placed within tolerance", tag), "hardware");
        }
      }
      AssemblyStepDone(assembly, d, si, "place" + kind, k,
                       seen_placed.count(tag) ? "seen where the plan put it"
                                              : "released; its tag is not in view");
      EmitEvent({robot_.Now(),
                 "piece",
                 fmt::format("attached piece {} to the {}", tag, d.name),
                 std::to_string(tag),
                 "attached",
                 "",
                 -1,
                 -1,
                 -1,
                 {tag}});
    }
    RAMPART_DEMAND(placed.size() == d.pieces.size(),
                   "the assembly plan of {} ended with {} of {} pieces placed", d.name,
                   placed.size(), d.pieces.size());
    Emit("structure", fmt::format("{} assembled", d.name), d.name, "assembled");
  }
  // carry the whole structure to the feature: pick it up by the piece nearest the robot
  int near_tag = plan.tags[0];
  for (std::size_t k = 0; k < d.pieces.size(); ++k) {
    if (d.pieces[k].pose.x() <= x_min + 1e-9 && d.pieces[k].level == 0) near_tag = plan.tags[k];
  }
  const int ref_tag = *std::min_element(plan.tags.begin(), plan.tags.end());
  Pose2 frame = site;             // where the structure's frame is now, as the robot believes
  Pose2 axis;                     // the structure's axis as built, in that frame
  std::optional<Pose2> seen_gap;  // relook_gap: the gap as seen again after a bridge set off it
  double camera_shift_m = 0.0;    // relook_gap: where the felt edge puts the camera's gap
  bool sighted = false;           // sight_gap: once per placement
  // recovery (`trial_set_down`): a ramp fetched assembled has taught the arm nothing of its
  // bias, and a ramp set with its far end over a ledge higher than the arm lifts from rests on
  // it whole, never to be lifted again: it is set down once where it stands, and its landing
  // teaches the arm's bias before the placement that cannot be undone
  if (d.kind == "ramp" && !single && assembled && bias_samples_ == 0 &&
      plan.size_m > kArmLift_m + kRampRideUp_m) {
    const Pose2 ref_was = belief_.pieces().at(ref_tag).pose;
    if (Recover(RecoveryKind::kTrialSetDown,
                fmt::format("the {} was fetched assembled (no placement has shown the arm's "
                            "bias) and its {:.2f} m ledge is higher than the arm lifts from: set "
                            "it down once where it stands first",
                            d.name, plan.size_m))) {
      Observe();
      RAMPART_RETURN_IF_ENDED(PickUp(near_tag, "pickUpStructure"));
      for (int tag : plan.tags) belief_.mutable_pieces()[tag].carried = true;
      RAMPART_RETURN_IF_ENDED(PlaceAt(ref_tag, ref_was, robot_.EstimatedPose().pose,
                                      "placeStructure", plan.tags, 1.0, kPi, Learn::kAlways));
    }
  }
  for (int attempt = 0;; ++attempt) {
    // re-perceive the as-built structure (its shape in its own frame)
    Observe();
    seen_built.clear();
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      const auto it = belief_.pieces().find(plan.tags[k]);
      // a structure found assembled stands as designed (StandsAsDesigned): its pieces abut
      // as the design's, and their sightings, minutes apart, differ only by the drift between
      // (2-4 cm: a ramp taken for that much longer was set that much short of its ledge)
      Pose2 p = single || assembled || it == belief_.pieces().end()
                    ? d.pieces[k].pose
                    : frame.Inverse() * it->second.pose;
      if (d.pieces[k].kind == PieceKind::kBlock) {
        // a block's tag gives its yaw only modulo a quarter turn
        p = Pose2(p.translation(), d.pieces[k].pose.yaw() +
                                       std::remainder(p.yaw() - d.pieces[k].pose.yaw(), kPi / 2));
      }
      as_built[plan.tags[k]] = p;
      if (it != belief_.pieces().end() && it->second.sightings > 0) seen_built[plan.tags[k]] = p;
    }
    // the reference piece's pose in the structure frame, as built
    Pose2 ref_in_structure = as_built[ref_tag];
    if (single) ref_in_structure = d.pieces[0].pose;
    // the structure's own frame as built (fitted to the pieces seen): that frame, not the
    // site's, goes onto the feature
    axis = single ? Pose2() : FitDesign(d, plan.tags, seen_built).value_or(Pose2());
    RAMPART_RETURN_IF_ENDED(PickUp(near_tag, "pickUpStructure"));
    // one piece is its own structure: the plan's pickUp is this one, its place the release at
    // the feature
    if (single && attempt == 0 && assembly.Current())
      AssemblyStepDone(assembly, d, si, assembly.Current()->action, 0, "picked up");
    if (!single) {
      RAMPART_ASSIGN_OR_END(std::vector<int> left,
                            LeftBehind(plan.tags, near_tag, frame, as_built, doubted));
      if (!left.empty() && options_.recovery) {
        // a piece stacked on another stayed with its support, whose tag it may cover
        std::vector<std::size_t> slots;
        std::size_t lifted = 0;
        for (std::size_t k = 0; k < plan.tags.size(); ++k) {
          if (std::count(left.begin(), left.end(), plan.tags[k])) slots.push_back(k);
          if (plan.tags[k] == near_tag) lifted = k;
        }
        left.clear();
        for (const std::size_t k : StayedBehind(RestsOn(d), slots, lifted))
          left.push_back(plan.tags[k]);
      }
      if (!left.empty()) {
        // the magnets did not hold a joint: set what came along against what stayed
        if (!Recover(RecoveryKind::kRejoin,
                     fmt::format("pieces {} stayed behind when the {} was lifted; set the "
                                 "rest against them again",
                                 fmt::join(left, ", "), d.name)) ||
            attempt >= options_.max_retries) {
          return End(Outcome::kFailed, EndReason::kStructureFellApart,
                     fmt::format("the {} does not hold together", d.name), "hardware");
        }
        RAMPART_RETURN_IF_ENDED(Rejoin(d, plan.tags, left, frame, as_built));
        continue;
      }
    }
    for (int tag : plan.tags) {
      belief_.mutable_pieces()[tag].carried = true;
      ClearUnder(tag);
    }
    // as built the structure may be longer than designed (pieces join within 2 cm): keep its
    // far end where the design's is (a ramp's top at the ledge, not into it; a bridge stays
    // centred), measured along its fitted frame
    double far_design = -1e9, far_built = -1e9;
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      far_design = std::max(far_design, d.pieces[k].pose.x());
      far_built = std::max(far_built, (axis.Inverse() * as_built[plan.tags[k]]).x());
    }
    const double longer = single || d.kind != "ramp" ? 0.0 : std::max(0.0, far_built - far_design);
    // a ramp's top is its highest wedge's far end: an upper layer set back on the block under it
    // (a stacked joint closes within 1.2 cm, and no magnet pulls it flush) leaves the top short
    // of the far end below by as much, on top of the aim's kRampShort_m
    const double top_back =
        single || d.kind != "ramp" ? 0.0 : TopSetBack(d, plan.tags, axis, as_built);
    // recovery: the estimate may have drifted since the map located the feature (no tag is in
    // view while the structure is carried): the feature moves with the landmark's shift
    Pose2 feature = plan.pose;
    if (d.kind == "ramp" && ledge_landmark_) {
      RAMPART_ASSIGN_OR_END(const auto now, RelocalizeLedge(plan.pose));
      if (now) feature = *now;
    } else if (d.kind == "ramp") {
      // no landmark (a platform): the edge itself is seen again
      RAMPART_ASSIGN_OR_END(const auto now, RelookLedge(plan.pose, plan.size_m));
      if (now) feature = *now;
    }
    if (d.kind == "bridge" && !seen_gap) {
      feature = AlongFeltEdge(plan);
      // the felt edge against the camera's map: the front camera's error along the gap's axis
      // (a fresh look shows it alike), unless the learnt bias corrects the fresh frames
      camera_shift_m = camera_bias_m_ ? 0.0 : (plan.pose.Inverse() * feature).x();
      // recovery: the estimate drifted since the gap was mapped (the lift's and the carry's
      // turns): the gap is seen again, holding the bridge, and the bridge goes where it is now
      if (!single && !sighted) {
        sighted = true;
        RAMPART_ASSIGN_OR_END(const std::optional<Pose2> now,
                              SightGap(d, feature, plan.size_m, plan.narrowed_m, camera_shift_m,
                                       FeltEdgeShift(plan.pose, plan.size_m, felt_drops_,
                                                     kFeltFront_m, kFeltEdgeWindow_m, 0.0)
                                           .has_value()));
        if (now) {
          seen_gap = *now;
          feature = *now;
        }
      }
    } else if (d.kind == "bridge") {
      feature = *seen_gap;
    }
    // a ramp's top is set short of its ledge by half the gap the wheels bridge (3 cm), so that
    // an error either way leaves it neither into the ledge nor beyond the wheels' reach
    const double short_of = d.kind == "ramp" && !single ? ramp_short_m_ : 0.0;
    if (d.kind == "ramp") ramp_ledge_ = feature;
    ramp_longer_ = longer;
    // the ramp goes nearer its ledge by its top's set-back, at most by the aim's own shortfall:
    // its far end below then at the ledge at most, where a placement into it is refused and
    // backed off (kRampBackOff_m)
    const double forward = std::clamp(top_back, 0.0, short_of);
    const Pose2 target =
        feature * Pose2(-longer - short_of + forward, 0, 0) * axis.Inverse() * ref_in_structure;
    const Pose2 stance = feature * Pose2(x_min - kStance_m, 0, 0);
    // a ramp that would go into its ledge (the estimate drifted toward it) backs off 1 cm at a
    // time: the wheels bridge a gap of up to 3 cm between its top and the ledge
    const std::optional<Pose2> back_off =
        d.kind == "ramp"
            ? std::optional<Pose2>(target.Inverse() * feature * Pose2(-kRampBackOff_m, 0, 0) *
                                   feature.Inverse() * target)
            : std::nullopt;
    RAMPART_ASSIGN_OR_END(const PlaceCheck c,
                          PlaceAt(ref_tag, target, stance, "placeStructure", plan.tags, kPlaceTol_m,
                                  kPlaceTolRad, Learn::kAlways, back_off));
    // where the structure lies now: fitted to the pieces seen after the release (two or more,
    // or a wedge, whose heading is whole), else by its reference piece, else as sent; pieces
    // not seen follow it
    const std::optional<Pose2> lies = single ? std::nullopt : FitFresh(d, plan.tags);
    frame = lies     ? *lies * axis.Inverse()
            : c.seen ? belief_.pieces().at(ref_tag).pose * ref_in_structure.Inverse()
                     : feature * axis.Inverse();
    for (int tag : plan.tags) {
      SeenPiece& p = belief_.mutable_pieces()[tag];
      if (robot_.Now() - p.seen_s > 0.5) p.pose = frame * as_built[tag];
    }
    // recovery: a bridge that landed where it was sent may still lie off the gap, when the
    // estimate drifted since the gap was mapped: it is checked against the gap seen again
    if (c.landed && d.kind == "bridge" && !single) {
      RAMPART_ASSIGN_OR_END(const std::optional<Pose2> gap,
                            RelookGap(d, frame * axis, feature, camera_shift_m));
      if (gap) {
        seen_gap = *gap;
        continue;
      }
    }
    if (c.landed) break;
    if (!Recover(RecoveryKind::kRetryPlace,
                 fmt::format("{} landed off the feature; pick it up again", d.name)) ||
        attempt >= options_.max_retries) {
      return End(Outcome::kFailed, EndReason::kStructureNotPlaced,
                 fmt::format("{} could not be placed on the feature", d.name), "hardware");
    }
  }
  // confirm (`ramp_at_ledge`): the tags seen after the release say whether the ramp stands on
  // the robot's ground or rides its ledge, where no climb starts
  if (d.kind == "ramp") {
    RAMPART_ASSIGN_OR_END(const std::optional<Pose2> set_back,
                          ConfirmRampAtLedge(d, plan, near_tag, ref_tag, frame * axis));
    if (set_back) frame = *set_back * axis.Inverse();
  }
  for (int tag : plan.tags) belief_.mutable_pieces()[tag].used = true;
  result_.structures[si].t_placed_s = robot_.Now();
  if (single && assembly.Current())
    AssemblyStepDone(assembly, d, si, assembly.Current()->action, 0, "placed on the feature");
  result_.structures[si].z_m = robot_.EstimatedPose().z_m;
  // where it lies (fitted after the release), not where the plan first sent it: the sighting of
  // the gap before the release may have moved it
  Emit("structure", fmt::format("{} placed at {}", d.name, (frame * axis).ToString()), d.name,
       "placed");
  // the feature's two regions are joined in the belief: the way between them is over the
  // structure, as it lies (the next action is resolved against that: UseJoinedWay)
  StructureLink link;
  link.structure = d.name;
  link.kind = d.kind;
  link.parameter = d.kind == "bridge" ? "length_m" : "incline_deg";
  link.size = d.kind == "bridge" ? d.length_m : d.incline_deg;
  link.pose = frame * axis;
  link.near_z_m = robot_.EstimatedPose().z_m;  // the ground its near end stands on
  belief_.JoinRegions(link);
  const auto ref_built = as_built.find(ref_tag);
  placed_.push_back(PlacedStructure{si, plan, near_tag, ref_tag, axis,
                                    ref_built != as_built.end() ? ref_built->second : Pose2(),
                                    x_min, single});
  Emit("note", fmt::format("{} joins the two regions of {} in the belief: the way over it is a {} "
                           "({} = {:.3f})",
                           d.name, built.feature, link.kind, link.parameter, link.size));
  return {};
}

}  // namespace rampart::planner::internal
