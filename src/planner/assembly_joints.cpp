/** @file
 * The mission executor's assembly executor: joints, lifts, rejoin, replacement.
 */
#include <limits>

#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** The site frame in which the seen pieces @p tags already stand as the design's pieces (within
 * kAssembledTol_m and kAssembledTolRad, a block's yaw modulo 90), or nullopt. */
std::optional<Pose2> Executor::AssembledSite(const Design& d, const std::vector<int>& tags) const {
  std::vector<SlotAndSighting> slots;
  for (std::size_t k = 0; k < d.pieces.size(); ++k) {
    const auto it = belief_.pieces().find(tags[k]);
    if (it == belief_.pieces().end()) return std::nullopt;
    slots.push_back({d.pieces[k].pose, it->second.pose, d.pieces[k].kind == PieceKind::kBlock});
  }
  return StandsAsDesigned(slots, kAssembledTol_m, kAssembledTolRad);
}

/** Recovery (`relook_pieces`, Experiment I): a structure with a block inferred under a wedge
 * (SeenPiece::inferred: fetched assembled) whose pieces do not stand as designed on the map
 * (AssembledSite) may only have been seen minutes apart, with the estimate's drift between
 * (up to 7 cm), and the inferred block keeps the pose of the sighting it was inferred from.
 * The robot looks at the pieces again, all in the same downward frames, from kRelook_m before
 * their centre (toward it from where it is, else turned by up to 70 degrees), and moves each
 * inferred block under its wedge as seen now (Belief::FollowHiddenBlocks). Once a mission. */
MaybeEnd Executor::RelookPieces(const Design& d, const std::vector<int>& tags) {
  if (!CanRecover(RecoveryKind::kRelookPieces) || d.pieces.size() < 2) return {};
  bool inferred = false;
  Position2 c(0, 0);
  for (int tag : tags) {
    const auto it = belief_.pieces().find(tag);
    if (it == belief_.pieces().end() || it->second.carried || it->second.used) return {};
    inferred |= it->second.inferred;
    c += it->second.pose.translation();
  }
  c /= static_cast<double>(tags.size());
  if (!inferred || AssembledSite(d, tags)) return {};
  if (!Recover(RecoveryKind::kRelookPieces,
               fmt::format("the {}'s pieces do not stand as designed on the map (a block "
                           "inferred under a wedge; sightings minutes apart): look at them "
                           "again from {:.2f} m before {:.2f}, {:.2f}",
                           d.name, kRelook_m, c.x(), c.y())))
    return {};
  Position2 dir = c - robot_.EstimatedPose().pose.translation();
  dir = dir.norm() > 1e-6 ? Position2(dir / dir.norm()) : Position2(1, 0);
  const double a0 = std::atan2(dir.y(), dir.x());
  bool arrived = false;
  for (const double turn : {0.0, 0.6, -0.6, 1.2, -1.2}) {
    const double a = a0 + turn;
    const Position2 view = c - kRelook_m * Position2(std::cos(a), std::sin(a));
    if (!IsStandable(view)) continue;
    RAMPART_ASSIGN_OR_END(const Reach drove, DriveTo(view, 0.05, a, "look at the pieces"));
    if (drove == Reach::kArrived) {
      arrived = true;
      break;
    }
  }
  for (int k = 0; k < 3 && arrived; ++k) Observe();
  const int moved = belief_.FollowHiddenBlocks(robot_.EstimatedPose().z_m);
  std::vector<std::string> poses;
  for (int tag : tags) {
    const SeenPiece& p = belief_.pieces().at(tag);
    poses.push_back(fmt::format("{} {}{} z {:.3f}", tag, p.pose.ToString(),
                                p.inferred ? " (inferred)" : "", p.z_top_m));
  }
  Emit("perception",
       fmt::format("looked at the {}'s pieces again{}: {}; {} inferred block(s) moved under "
                   "their wedge; {}",
                   d.name, arrived ? "" : " (no viewpoint reached: the last sightings)",
                   fmt::join(poses, ", "), moved,
                   AssembledSite(d, tags) ? "they stand as designed" : "still not as designed"),
       "detected");
  return {};
}

/** The largest part of design @p d whose seen pieces @p tags already stand as the design's
 * among themselves, each with the piece it rests on (LargestStandingSubset, within
 * kAssembledTol_m and kAssembledTolRad), when the whole does not (AssembledSite), or nullopt.
 * Recovery (`partial_assembly`): a set-up fault moved one piece of a ramp fetched assembled —
 * its low wedge 10-20 cm away — while the block and the wedge on it stayed; assembling from
 * scratch picked up the block with the wedge still on it and then lifted all three to place
 * that wedge, 8-9 cm off its target every time. In a design with nothing stacked (a bridge),
 * pieces count when seen joined by their magnets (within kJoinTol_m of flush): a set-up fault
 * left a bridge's block against its first wedge, and lifting the block to place it lifted the
 * wedge too. */
std::optional<StandingSubset> Executor::PartlyAssembled(const Design& d,
                                                        const std::vector<int>& tags) const {
  if (!options_.recovery || d.pieces.size() < 3) return std::nullopt;
  std::vector<SlotAndSighting> slots;
  for (std::size_t k = 0; k < d.pieces.size(); ++k) {
    const auto it = belief_.pieces().find(tags[k]);
    if (it == belief_.pieces().end()) return std::nullopt;
    slots.push_back({d.pieces[k].pose, it->second.pose, d.pieces[k].kind == PieceKind::kBlock});
  }
  // in a design with nothing stacked (a bridge), pieces seen this close to flush were joined
  // by their magnets (SeenJoined): the only evidence that they stand together
  const std::vector<int> rests_on = RestsOn(d);
  const bool flat = std::all_of(rests_on.begin(), rests_on.end(), [](int r) { return r < 0; });
  return LargestStandingSubset(slots, rests_on, kAssembledTol_m, kAssembledTolRad,
                               flat ? kJoinTol_m : -1.0);
}

/** The tag of the piece of @p tags standing on slot @p k of @p d, or -1. */
int Executor::CoveringTag(const Design& d, std::size_t k, const std::vector<int>& tags) {
  const std::vector<int> rests_on = RestsOn(d);
  for (std::size_t j = 0; j < rests_on.size() && j < tags.size(); ++j)
    if (rests_on[j] == static_cast<int>(k)) return tags[j];
  return -1;
}

/** For each slot of @p d, the slot it stands on (one level down, centred within 2 cm), or -1
 * for the ground. */
std::vector<int> Executor::RestsOn(const Design& d) {
  std::vector<int> rests_on;
  for (std::size_t k = 0; k < d.pieces.size(); ++k) {
    int below = -1;
    for (std::size_t j = 0; j < d.pieces.size(); ++j) {
      if (d.pieces[j].level == d.pieces[k].level - 1 &&
          (d.pieces[j].pose.translation() - d.pieces[k].pose.translation()).norm() < 0.02)
        below = static_cast<int>(j);
    }
    rests_on.push_back(below);
  }
  return rests_on;
}

/** stacked_joint: where slot @p j of @p d stands, as a placed slot of its own level (of
 * @p placed, pieces @p tags) seen in the look just taken puts it: that piece's sighting moved
 * by the design's relative pose from its slot to @p j's (in the frame of @p site, a block's
 * heading taken in the quarter turn of its slot's). A piece set on @p j covers its tag, but the
 * pieces of its level were pulled flush against it by the magnets (side joints, within
 * millimetres), so they say where it is in the same frame as the piece on it. Of those seen, the
 * one whose sighting errs least at @p j: a tag's position within kTagSeen_m, its heading within
 * kBlockHeadingRad for a block (a flat square tag seen from above) and kWedgeHeadingRad for a
 * wedge (its tag on the 45 deg incline), the heading's error growing with the distance between
 * the slots. @returns nullopt when none of them was seen in that look. */
std::optional<Pose2> Executor::LayerSeenNow(const Design& d, const Pose2& site, std::size_t j,
                                            const std::vector<std::size_t>& placed,
                                            const std::vector<int>& tags) const {
  std::optional<Pose2> best;
  double best_err = std::numeric_limits<double>::infinity();
  for (const std::size_t m : placed) {
    if (m == j || d.pieces[m].level != d.pieces[j].level) continue;
    const auto it = belief_.pieces().find(tags[m]);
    if (it == belief_.pieces().end() || it->second.sightings == 0 || it->second.inferred ||
        robot_.Now() - it->second.seen_s > 0.5)
      continue;
    const bool block = d.pieces[m].kind == PieceKind::kBlock;
    const Pose2 rel = d.pieces[m].pose.Inverse() * d.pieces[j].pose;
    const double err = std::hypot(
        kTagSeen_m, rel.translation().norm() * (block ? kBlockHeadingRad : kWedgeHeadingRad));
    if (err >= best_err) continue;
    // the sighting in the site's frame, a block's heading in its slot's quarter turn
    Pose2 seen = site.Inverse() * it->second.pose;
    if (block)
      seen = Pose2(
          seen.translation(),
          d.pieces[m].pose.yaw() + std::remainder(seen.yaw() - d.pieces[m].pose.yaw(), kPi / 2));
    best_err = err;
    best = site * seen * rel;
  }
  return best;
}

/** How far the top of ramp @p d (the far end of its highest wedge, the farthest on its level)
 * as built (@p as_built, by tag @p tags, in the frame @p axis fitted to it) lies back from its
 * far end below (the farthest piece's, the lowest of those as far), beyond the design's own
 * difference: an upper layer set
 * back on its blocks. Negative when the top lies forward. 0 with no wedge. */
double Executor::TopSetBack(const Design& d, const std::vector<int>& tags, const Pose2& axis,
                            const std::map<int, Pose2>& as_built) {
  std::optional<std::size_t> top, far;
  for (std::size_t k = 0; k < d.pieces.size() && k < tags.size(); ++k) {
    if (!as_built.count(tags[k])) return 0.0;
    if (!far || d.pieces[k].pose.x() > d.pieces[*far].pose.x() + 1e-9 ||
        (d.pieces[k].pose.x() > d.pieces[*far].pose.x() - 1e-9 &&
         d.pieces[k].level < d.pieces[*far].level))
      far = k;
    if (d.pieces[k].kind != PieceKind::kWedge) continue;
    if (!top || d.pieces[k].level > d.pieces[*top].level ||
        (d.pieces[k].level == d.pieces[*top].level &&
         d.pieces[k].pose.x() > d.pieces[*top].pose.x()))
      top = k;
  }
  if (!top || !far) return 0.0;
  const auto built_x = [&](std::size_t k) { return (axis.Inverse() * as_built.at(tags[k])).x(); };
  return (built_x(*far) - built_x(*top)) - (d.pieces[*far].pose.x() - d.pieces[*top].pose.x());
}

/** The slot already placed that slot @p k of @p d joins (the nearest one, beside or under it;
 * of two as near, the one beside it on its level, whose face the magnets pull it against), if
 * any. */
std::optional<std::size_t> Executor::PlacedNeighbour(const Design& d, std::size_t k,
                                                     const std::vector<std::size_t>& placed) {
  std::optional<std::size_t> best;
  double best_d = 0.09;  // 80 mm pieces: a neighbour's centre is one side length away
  for (const std::size_t j : placed) {
    const double dz = 0.08 * (d.pieces[k].level - d.pieces[j].level);
    const double dist =
        std::hypot((d.pieces[k].pose.translation() - d.pieces[j].pose.translation()).norm(), dz);
    const bool beside = d.pieces[j].level == d.pieces[k].level;
    if (dist < best_d - 1e-6 || (dist <= best_d + 1e-6 && beside)) {
      best_d = dist;
      best = j;
    }
  }
  return best;
}

/** Where slot @p k goes so that it abuts slot @p j (piece @p tag_j) where the robot last saw
 * that piece, with 3 mm to spare for the magnets to close. A block, square under quarter turns,
 * is sent in the quarter turn nearest its neighbour's heading, so that an arm error fixed in
 * the gripper's frame (mis-calibrated encoders) moves both pieces alike (unless
 * @p as_designed: then its yaw is the design's). */
Pose2 Executor::AgainstNeighbour(const Design& d, const Pose2& site, std::size_t j, int tag_j,
                                 std::size_t k, bool as_designed, double spare_m) const {
  const SeenPiece& n = belief_.pieces().at(tag_j);
  return AbuttingTarget(n.pose, n.kind == PieceKind::kBlock, site.yaw() + d.pieces[j].pose.yaw(),
                        d.pieces[j].pose.Inverse() * d.pieces[k].pose,
                        d.pieces[k].kind == PieceKind::kBlock, as_designed, spare_m);
}

/** After lifting a structure by @p near_tag: turns a little and looks, and @returns the pieces
 * of @p tags still lying where they were (the joint to them did not hold); the pieces that came
 * along turned with the robot. A piece whose tag cannot be seen from here is not listed, unless
 * it is in @p doubted (its joint could not be confirmed when it was made) and recovery
 * `look_behind` looks at it from its tag's side; a piece looked at leaves @p doubted. */
Result<std::vector<int>> Executor::LeftBehind(const std::vector<int>& tags, int near_tag,
                                              const Pose2& frame,
                                              const std::map<int, Pose2>& as_built,
                                              std::set<int>& doubted) {
  RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", "check the lift"));
  const Pose2 lifted_at = robot_.EstimatedPose().pose;
  const double yaw = lifted_at.yaw();
  RAMPART_ASSIGN_OR_END(const BehaviourStatus st,
                        Execute(TurnInPlace{yaw + 0.35}, "turn", "check the lift"));
  if (!st.succeeded()) return {};
  std::vector<int> left;
  for (int look = 0; look < 2; ++look) {
    Observe();
    for (int tag : tags) {
      if (tag == near_tag || std::count(left.begin(), left.end(), tag)) continue;
      const SeenPiece& p = belief_.pieces().at(tag);
      if (robot_.Now() - p.seen_s > 0.5) continue;
      if ((p.pose.translation() - (frame * as_built.at(tag)).translation()).norm() < 0.03)
        left.push_back(tag);
    }
  }
  if (!left.empty() || !options_.recovery) return left;
  // recovery (look_behind): a wedge whose joint is in doubt (a piece set against it, unseen,
  // landed farther from flush than the magnets pull: a block 3.1 cm and 6 deg off does not
  // join the far wedge, and the bridge goes onto the gap without it) and whose tag,
  // on its incline, faces away from the lift was not seen: it is looked at from that side
  for (int tag : tags) {
    if (tag == near_tag || !doubted.count(tag) || !CanRecover(RecoveryKind::kLookBehind)) continue;
    const SeenPiece& p = belief_.pieces().at(tag);
    if (p.kind != PieceKind::kWedge || robot_.Now() - p.seen_s <= 0.5) continue;
    const Pose2 before = frame * as_built.at(tag);
    const Pose2 view = InclineViewpoint(before, kStance_m);
    if (!IsStandable(view.translation())) continue;
    if (!Recover(RecoveryKind::kLookBehind,
                 fmt::format("piece {}'s tag was not in view after the lift: look at it from "
                             "{} to tell whether it came along",
                             tag, view.ToString())))
      break;
    doubted.erase(tag);  // looked at once: seen or not, it is not looked at again
    RAMPART_ASSIGN_OR_END(const Reach drove,
                          DriveTo(view.translation(), 0.05, view.yaw(), "check the lift"));
    if (drove != Reach::kArrived) continue;
    for (int look = 0; look < 2; ++look) Observe();
    const SeenPiece& q = belief_.pieces().at(tag);
    const bool fresh = robot_.Now() - q.seen_s <= 0.5;
    const bool stayed = fresh && StayedWhereItLay(q.pose, before, lifted_at,
                                                  robot_.EstimatedPose().pose, kLookBehind_m);
    Emit("note", fmt::format("piece {} {}", tag,
                             !fresh   ? "not seen from there either: taken to have come along"
                             : stayed ? "still lies where it was: it stayed behind"
                                      : "not where it was: it came along"));
    if (stayed) left.push_back(tag);
  }
  return left;
}

/** Sets the carried part of a structure (@p tags but @p left) down against the part that
 * stayed behind: one carried piece beside a piece left behind goes against it as the robot
 * sees it now, the rest of the carried part moves with it rigidly. */
MaybeEnd Executor::Rejoin(const Design& d, const std::vector<int>& tags,
                          const std::vector<int>& left, const Pose2& frame,
                          const std::map<int, Pose2>& as_built) {
  std::vector<int> carried;
  std::vector<std::size_t> left_slots;
  for (std::size_t k = 0; k < tags.size(); ++k) {
    if (std::count(left.begin(), left.end(), tags[k])) {
      left_slots.push_back(k);
    } else {
      carried.push_back(tags[k]);
    }
  }
  for (int tag : carried) {
    belief_.mutable_pieces()[tag].carried = true;
    ClearUnder(tag);
  }
  auto slot = [&](int tag) {
    return static_cast<std::size_t>(std::find(tags.begin(), tags.end(), tag) - tags.begin());
  };
  std::optional<Pose2> move;
  for (int c : carried) {
    if (const auto l = PlacedNeighbour(d, slot(c), left_slots)) {
      const Pose2 desired = AgainstNeighbour(d, frame, *l, tags[*l], slot(c), true);
      move = desired * (frame * as_built.at(c)).Inverse();
      break;
    }
  }
  const int ref = *std::min_element(carried.begin(), carried.end());
  const Pose2 now = frame * as_built.at(ref);
  const Pose2 target = move ? *move * now : now;
  const Pose2 stance = frame * Pose2(d.pieces[slot(ref)].pose.x() - kStance_m, 0, 0);
  RAMPART_RETURN_IF_ENDED(PlaceAt(ref, target, stance, "placeStructure", carried, kJoinTol_m,
                                  kJoinTolRad, Learn::kIfOff));
  return {};
}

/** The frame of structure @p d as it lies, fitted to its pieces seen in the last half second
 * (two or more, or a wedge, whose heading is whole), or nullopt. */
std::optional<Pose2> Executor::FitFresh(const Design& d, const std::vector<int>& tags) const {
  std::map<int, Pose2> fresh;
  bool wedge_seen = false;
  for (std::size_t k = 0; k < d.pieces.size(); ++k) {
    const SeenPiece& p = belief_.pieces().at(tags[k]);
    if (robot_.Now() - p.seen_s > 0.5 || p.sightings == 0) continue;
    fresh[tags[k]] = p.pose;
    wedge_seen = wedge_seen || d.pieces[k].kind == PieceKind::kWedge;
  }
  if (fresh.size() < 2 && !wedge_seen) return std::nullopt;
  return FitDesign(d, tags, fresh);
}

/** Recovery (`replace_ramp`, Experiment I): a climb stopped by the ramp (a drop ahead: its top
 * short of the ledge; a step: into the drawer's front or off its line) or a foot that cannot be
 * reached: the robot, backed off, lifts the ramp again by its near piece @p near_tag, locates
 * the ledge again (RelocalizeLedge) and sets the ramp down against it — 3 cm further toward
 * the ledge after a drop, 2 cm further back after a step (ramp_short_m_, kept within -6..5
 * cm) — then climbs along where it now lies. After a step, where the wheels felt it
 * (@p felt_step: kStepFront_m ahead of the pose where the climb stopped, estimate) says how far
 * the ledge the ramp was set against (ramp_ledge_) lies beyond the real one (`felt_ledge`: a
 * front camera mounted 5 cm off along its axis shows the drawers' fronts, and so the ledge,
 * 5 cm off; 2 cm steps, kept within 5 cm, left the ramp in the drawer three times): the ramp's
 * top is then set kRampShort_m short of the felt step (kept within 15 cm), when that is further
 * back than the 2 cm step. At most three times a mission; off without recovery.
 * @returns where the ramp lies now (fitted to its pieces seen), or nullopt when not re-placed. */
Result<std::optional<Pose2>> Executor::ReplaceRamp(const Design& d, const Plan& plan, int near_tag,
                                                   int ref_tag, const Pose2& axis,
                                                   const Pose2& ref_in_structure, double x_min,
                                                   FailureReason why,
                                                   std::optional<Position2> felt_step,
                                                   double stopped_above_foot_m) {
  if (d.kind != "ramp" || d.pieces.size() < 2 || !CanRecover(RecoveryKind::kReplaceRamp))
    return std::nullopt;
  // a drop means a gap wider than the 3 cm the wheels bridge: at least that much nearer (a
  // camera mounted off along its axis biases the ledge seen by as much as 5 cm)
  const double step = why == FailureReason::kDropAhead        ? -0.03
                      : why == FailureReason::kBlockedByLedge ? 0.02
                                                              : 0.0;
  // once the felt step placed it, the ramp's top may stay further back than 5 cm
  double short_of = std::clamp(ramp_short_m_ + step, -0.06, felt_ledge_ ? kMaxRampShort_m : 0.05);
  if (why == FailureReason::kBlockedByLedge && felt_step && ramp_ledge_) {
    const std::optional<double> measured = RampShortOfFeltStep(
        *ramp_ledge_, *felt_step, stopped_above_foot_m, kRampShort_m, kBlockSide_m);
    const double before = -(ramp_ledge_->Inverse() * *felt_step).x();
    // felt_ledge acts only through replace_ramp: logged only when that is accepted (review)
    if (measured && *measured > short_of && CanRecover(RecoveryKind::kReplaceRamp) &&
        Recover(
            RecoveryKind::kFeltLedge,
            fmt::format("the climb met a step {:.3f} m before the ledge's edge as located "
                        "(at {:.3f}, {:.3f}; stopped {:.3f} m up): the ramp's top goes "
                        "{:.3f} m short of that edge",
                        before, felt_step->x(), felt_step->y(), stopped_above_foot_m, *measured))) {
      short_of = std::min(*measured, kMaxRampShort_m);
      felt_ledge_ = true;
    }
  }
  if (!Recover(RecoveryKind::kReplaceRamp,
               fmt::format("the climb {}: lift the {} again and set it against the ledge {:.3f} "
                           "m short of its edge",
                           why == FailureReason::kDropAhead        ? "met a drop at the top"
                           : why == FailureReason::kBlockedByLedge ? "was stopped by a step"
                                                                   : "could not start",
                           d.name, short_of)))
    return std::nullopt;
  ramp_short_m_ = short_of;
  Observe();
  RAMPART_RETURN_IF_ENDED(PickUp(near_tag, "pickUpStructure"));
  for (int tag : plan.tags) {
    belief_.mutable_pieces()[tag].carried = true;
    ClearUnder(tag);
  }
  // the ledge located again: by the drawers' label and fronts, else (a platform's) seen again
  // from behind it, as before the first placement
  const Pose2 set_against = ramp_ledge_.value_or(plan.pose);
  std::optional<Pose2> relocalized;
  if (ledge_landmark_) {
    RAMPART_ASSIGN_OR_END(relocalized, RelocalizeLedge(plan.pose));
  } else {
    RAMPART_ASSIGN_OR_END(relocalized, RelookLedge(set_against, plan.size_m));
  }
  const Pose2 feature = relocalized.value_or(ledge_landmark_ ? plan.pose : set_against);
  ramp_ledge_ = feature;
  const Pose2 target =
      feature * Pose2(-ramp_longer_ - short_of, 0, 0) * axis.Inverse() * ref_in_structure;
  const Pose2 stance = feature * Pose2(x_min - kStance_m, 0, 0);
  const Pose2 back =
      target.Inverse() * feature * Pose2(-kRampBackOff_m, 0, 0) * feature.Inverse() * target;
  RAMPART_ASSIGN_OR_END(const PlaceCheck c,
                        PlaceAt(ref_tag, target, stance, "placeStructure", plan.tags, kPlaceTol_m,
                                kPlaceTolRad, Learn::kAlways, back));
  const std::optional<Pose2> lies = FitFresh(d, plan.tags);
  const Pose2 frame = lies     ? *lies * axis.Inverse()
                      : c.seen ? belief_.pieces().at(ref_tag).pose * ref_in_structure.Inverse()
                               : feature * axis.Inverse();
  for (std::size_t k = 0; k < d.pieces.size(); ++k) {
    SeenPiece& p = belief_.mutable_pieces()[plan.tags[k]];
    if (robot_.Now() - p.seen_s > 0.5) p.pose = frame * d.pieces[k].pose;
  }
  Emit("structure", fmt::format("{} placed again at {}", d.name, feature.ToString()), d.name,
       "placed");
  // confirm (`ramp_at_ledge`) as after the first placement
  RAMPART_ASSIGN_OR_END(const std::optional<Pose2> set_back,
                        ConfirmRampAtLedge(d, plan, near_tag, ref_tag, frame * axis));
  return set_back.value_or(frame * axis);
}

/** Recovery (`replace_bridge`, Experiment II): a crossing stopped at a drop on the near table
 * (@p stopped, level with the bridge's foot @p foot_z), the bridge @p lies as seen now (FitFresh)
 * with its near end beyond the edge the wheels felt there (kFeltFront_m ahead of the pose): it
 * was set down on the far side, not across the gap (a drift of the estimate while it was
 * carried, or `felt_edge` trusting a drop felt elsewhere, can put its near end 10 cm beyond
 * the edge). Its pieces seen at the near table's height or above (a bridge that fell in is
 * out of reach), it is lifted by its near piece @p near_tag and set down moved along its own
 * axis so that its near end rests before the felt edge by half what it is longer than the gap
 * on the map (BridgeShiftToFeltEdge). Twice a mission; off without recovery. @returns where it
 * lies now (fitted to its pieces seen), or nullopt when not re-placed. */
Result<std::optional<Pose2>> Executor::ReplaceBridge(const Design& d, const Plan& plan,
                                                     int near_tag, int ref_tag, const Pose2& lies,
                                                     const Pose2& stopped, double foot_z) {
  if (!CanRecover(RecoveryKind::kReplaceBridge)) return std::nullopt;
  double x0 = 1e9, x1 = -1e9;
  for (const Design::Piece& p : d.pieces) {
    x0 = std::min(x0, p.pose.x() - 0.04);
    x1 = std::max(x1, p.pose.x() + 0.04);
  }
  // the pieces seen now (FitFresh fitted the frame to them) stand on a table, not in the gap
  for (int tag : plan.tags) {
    const SeenPiece& p = belief_.pieces().at(tag);
    if (robot_.Now() - p.seen_s <= 0.5 && p.z_top_m < foot_z - 0.02) return std::nullopt;
  }
  const Position2 felt = stopped * Position2(kFeltFront_m, 0.0);
  const std::optional<double> shift =
      BridgeShiftToFeltEdge(lies, x0, x1, plan.size_m, felt, stopped.yaw());
  if (!shift) return std::nullopt;
  if (!Recover(
          RecoveryKind::kReplaceBridge,
          fmt::format("the crossing met the gap's edge at {:.3f}, {:.3f}, {:.3f} m before "
                      "the {}'s near end as seen now: lift it and set it {:.3f} m back "
                      "along its axis",
                      felt.x(), felt.y(), -((lies.Inverse() * felt).x() - x0), d.name, -*shift)))
    return std::nullopt;
  const Pose2 moved = lies * Pose2(*shift, 0.0, 0.0);
  const Pose2 ref_now = belief_.pieces().at(ref_tag).pose;
  RAMPART_RETURN_IF_ENDED(PickUp(near_tag, "pickUpStructure"));
  for (int tag : plan.tags) {
    belief_.mutable_pieces()[tag].carried = true;
    ClearUnder(tag);
  }
  const Pose2 target = moved * lies.Inverse() * ref_now;
  const Pose2 stance = moved * Pose2(x0 + 0.04 - kStance_m, 0, 0);
  RAMPART_RETURN_IF_ENDED(PlaceAt(ref_tag, target, stance, "placeStructure", plan.tags, kPlaceTol_m,
                                  kPlaceTolRad, Learn::kNever));
  const Pose2 now = FitFresh(d, plan.tags).value_or(moved);
  const Pose2 frame = now * lies.Inverse();
  for (int tag : plan.tags) {
    SeenPiece& p = belief_.mutable_pieces()[tag];
    if (robot_.Now() - p.seen_s > 0.5) p.pose = frame * p.pose;
  }
  Emit("structure", fmt::format("{} placed again at {}", d.name, now.ToString()), d.name, "placed");
  return now;
}

}  // namespace rampart::planner::internal
