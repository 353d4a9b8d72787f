/** @file
 * The mission executor's assembly executor: pick up and place pieces.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** The piece rests on the robot's ground (or, a wedge, on a block that does): the arm can
 * reach it from where the robot drives. */
bool Executor::OnRobotsGround(const SeenPiece& p) const {
  const double base = PieceBaseZ(p);
  const double z = robot_.EstimatedPose().z_m;
  return std::abs(base - z) < 0.03 ||
         (p.kind == PieceKind::kWedge && std::abs(base - 0.08 - z) < 0.03);
}

/** The arm can lift the piece again from the robot's ground: its base (PieceBaseZ) lies at most
 * kArmLift_m above that ground, as a piece set on one block does and one on two blocks does not. */
bool Executor::WithinArmsLift(const SeenPiece& p) const {
  const double base = PieceBaseZ(p);
  return base - robot_.EstimatedPose().z_m <= kArmLift_m;
}

int Executor::Available(PieceKind k) const {
  int n = 0;
  for (const auto& [tag, p] : belief_.pieces())
    n += (p.kind == k && !p.used && OnRobotsGround(p)) ? 1 : 0;
  return n;
}

/** Assigns seen, unused pieces to the design's slots; the lowest tag goes to the slot nearest
 * the robot (the simulator places a joined structure by its lowest-tagged piece). */
bool Executor::AssignPieces(const Design& d, std::vector<int>* tags) const {
  std::vector<int> wedges, blocks;
  for (const auto& [tag, p] : belief_.pieces()) {
    if (p.used || !OnRobotsGround(p)) continue;
    (p.kind == PieceKind::kWedge ? wedges : blocks).push_back(tag);
  }
  if (static_cast<int>(wedges.size()) < d.Count(PieceKind::kWedge) ||
      static_cast<int>(blocks.size()) < d.Count(PieceKind::kBlock))
    return false;
  std::sort(wedges.begin(), wedges.end());
  std::sort(blocks.begin(), blocks.end());
  // slots in order of increasing x (nearest the robot's side first)
  std::vector<std::size_t> order(d.pieces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return d.pieces[a].pose.x() < d.pieces[b].pose.x();
  });
  tags->assign(d.pieces.size(), -1);
  std::size_t wi = 0, bi = 0;
  for (std::size_t k : order) {
    (*tags)[k] = d.pieces[k].kind == PieceKind::kWedge ? wedges[wi++] : blocks[bi++];
  }
  return true;
}

MaybeEnd Executor::PickUp(int tag, const std::string& action) {
  for (int attempt = 0;; ++attempt) {
    const SeenPiece p = belief_.pieces().at(tag);
    // stand kStance_m from it, facing it, on the side nearest the robot that has room
    const Position2 here = robot_.EstimatedPose().pose.translation();
    std::optional<Pose2> stance;
    double best = std::numeric_limits<double>::infinity();
    const map::ElevationMap m = WorkingMap();
    const NavGrid g = Grid(m, tag);
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * kPi * k / 16;
      const Position2 s = p.pose.translation() + kStance_m * Position2(std::cos(a), std::sin(a));
      const auto idx = m.IndexAt(s);
      if (!idx || g.At(idx->x(), idx->y()) == NavCell::kBlocked) continue;
      double cost = 0;
      if (!PlanPath(g, here, s, 0.02, options_.navigation.unknown_cost, &cost)) continue;
      // prefer standing where the map is known: an unknown stance may be off the table
      int unknown = 0;
      const int r = static_cast<int>(std::ceil(0.10 / m.resolution()));
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const int x = idx->x() + dx, y = idx->y() + dy;
          if (dx * dx + dy * dy > r * r) continue;
          if (x < 0 || y < 0 || x >= g.size_x || y >= g.size_y || g.At(x, y) == NavCell::kUnknown)
            ++unknown;
        }
      }
      cost += 0.02 * unknown;
      if (cost < best) {
        best = cost;
        const Position2 d = p.pose.translation() - s;
        stance = Pose2(s, std::atan2(d.y(), d.x()));
      }
    }
    if (!stance) {
      // recovery: hemmed in by inflated obstacles (a table's edge, a piece): step out onto the
      // nearest free ground, look again, and search for a stance from there
      if (attempt < 2) {
        RAMPART_ASSIGN_OR_END(const bool stepped,
                              StepOntoFreeGround(g, here, fmt::format("piece {}", tag), action));
        if (stepped) continue;
      }
      return End(Outcome::kFailed, EndReason::kNoStanceAtPiece,
                 fmt::format("no room to reach piece {}", tag), "navigation");
    }
    RAMPART_ASSIGN_OR_END(const Reach drove,
                          DriveTo(stance->translation(), 0.02, stance->yaw(), action, tag));
    if (drove != Reach::kArrived) {
      RAMPART_ASSIGN_OR_END(
          const bool replanned,
          CorrectReplan(fmt::format("could not reach piece {}", tag), attempt < kReplans));
      if (!replanned || attempt >= options_.max_retries)
        return End(Outcome::kFailed, EndReason::kPieceUnreachable,
                   fmt::format("could not reach piece {}", tag), "navigation");
      continue;
    }
    Observe();  // re-perceive the piece before grasping
    RAMPART_ASSIGN_OR_END(const library::Behaviour& b, Ensure(action, "flat", action));
    RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(PickUpCmd(tag), b.name, action));
    // a behaviour that failed after the grasp still holds the piece: the robot knows what it
    // carries
    if (st.succeeded() || robot_.State().carried_tag >= 0) {
      belief_.mutable_pieces()[tag].carried = true;
      ClearUnder(tag);
      EmitEvent({robot_.Now(),
                 "piece",
                 fmt::format("picked up {} {}", PieceKindName(p.kind), tag),
                 std::to_string(tag),
                 "picked_up",
                 "",
                 -1,
                 -1,
                 -1,
                 {tag}});
      return {};
    }
    if (!Recover(RecoveryKind::kRetryPickup, st.message) || attempt >= options_.max_retries) {
      return End(Outcome::kFailed, EndReason::kPickFailed,
                 fmt::format("pick-up of piece {} failed: {}", tag, st.message),
                 st.failure == FailureReason::kNothingInReach ? "perception"
                                                              : CategoryOfFailure(st.failure));
    }
    // re-perceive the piece before the retry. A piece moved before the grasp (pushed, set up
    // elsewhere, fallen off what it rested on) beyond the arm's reach (0.035-0.445 m ahead,
    // 0.20 m to either side) may lie beside the robot, outside the downward camera's footprint
    // (1 m x 0.75 m ahead of the module), the one camera that sees the pieces' tags: where this
    // look does not see it, the belief keeps it where it was and every retry would reach for the
    // same spot; the robot looks around in place first. A piece seen off the robot's ground (on
    // another piece, fallen from the table) stays out of the arm's 0.1 m of height: no retry
    // reaches it.
    const double looked_s = robot_.Now();
    Observe();
    if (belief_.pieces().at(tag).seen_s < looked_s) {
      RAMPART_RETURN_IF_ENDED(LookAround(8));
    }
    const SeenPiece& now = belief_.pieces().at(tag);
    if (now.seen_s >= looked_s && !OnRobotsGround(now)) {
      return End(
          Outcome::kFailed, EndReason::kPickFailed,
          fmt::format("pick-up of piece {} failed: its tag is seen {:.3f} m above the robot's "
                      "ground: the piece lies off it, out of the arm's reach",
                      tag, now.z_top_m - robot_.EstimatedPose().z_m),
          "perception");
    }
  }
  return {};
}

/** The robot lifted piece @p tag: where it stood is now the ground it stood on. */
void Executor::ClearUnder(int tag) {
  const SeenPiece& p = belief_.pieces().at(tag);
  map::ElevationMap& m = belief_.mutable_map();
  const float z = static_cast<float>(robot_.EstimatedPose().z_m);
  const map::Index c = m.UncheckedIndexAt(p.pose.translation());
  const int r = static_cast<int>(std::ceil(0.07 / m.resolution()));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const map::Index i(c.x() + dx, c.y() + dy);
      if (m.IsInside(i) && dx * dx + dy * dy <= r * r && std::isfinite(m.at(i))) m.at(i) = z;
    }
  }
  // a step felt where the piece stood was the piece
  const int rf = static_cast<int>(std::ceil(0.16 / m.resolution()));
  for (int dy = -rf; dy <= rf; ++dy) {
    for (int dx = -rf; dx <= rf; ++dx) {
      const map::Index i(c.x() + dx, c.y() + dy);
      if (m.IsInside(i) && dx * dx + dy * dy <= rf * rf && felt_[m.LinearIndex(i.x(), i.y())] == 2)
        felt_[m.LinearIndex(i.x(), i.y())] = 0;
    }
  }
}

BehaviourCommand Executor::PickUpCmd(int tag) {
  planner::PickUp c;
  c.tag_id = tag;
  return c;
}

/** Confirm and correct: whether piece @p tag, re-perceived off its target after its release
 * (attempt @p attempt, from 0), is picked up and placed again. This is the assembly's normal
 * path, at most kPlaceCorrections times; with recovery on it is recovery `retry_place`, under
 * its cap and options_.max_retries. */
bool Executor::PlaceAgain(int attempt, int tag) {
  const std::string why = fmt::format("piece {} landed off its target; pick it up again", tag);
  return Correct(RecoveryKind::kRetryPlace, why, attempt < kPlaceCorrections) &&
         attempt < options_.max_retries;
}

/** Perceive before the release: at the placing stance the robot looks again; the pieces of
 * @p anchors (placed, seen) seen in this look say how far the pose estimate drifted since the
 * target was computed, and the target moves with them (ReleaseTarget, within kRetargetMax_m).
 * A move beyond that bound is taken when the placed pieces of @p placed and @p anchors seen in
 * this look show it alike (AgreedDrift within kDriftAgree_m): the estimate drifted by more than a
 * fetch's usual 2-4 cm (a turn's scale error over several look-arounds). Then the pieces of
 * @p placed not seen in this look (covered, hidden by the carried piece, a tag facing away) move
 * with it too, since they stand where they were, and the motion is returned in @p drift (for the
 * stance and the site); else @p drift is left empty. */
Pose2 Executor::RetargetAtStance(const Pose2& target, const std::vector<int>& anchors,
                                 const std::vector<int>& placed, std::optional<Pose2>* drift) {
  std::map<int, Pose2> before;  // the pieces that show the drift, as last seen
  std::map<int, Pose2> held;    // every placed piece, as the belief holds it
  for (const int tag : anchors) {
    const auto it = belief_.pieces().find(tag);
    if (it != belief_.pieces().end() && it->second.sightings > 0 && !it->second.inferred)
      before[tag] = it->second.pose;
  }
  std::map<int, Pose2> others;  // the placed pieces beside the anchors that may show it too
  for (const int tag : placed) {
    const auto it = belief_.pieces().find(tag);
    if (it == belief_.pieces().end() || it->second.carried) continue;
    held[tag] = it->second.pose;
    if (it->second.sightings > 0 && !it->second.inferred && !before.count(tag))
      others[tag] = it->second.pose;
  }
  Observe();
  const auto fresh = [&](int tag) {
    const SeenPiece& p = belief_.pieces().at(tag);
    return p.sightings > 0 && robot_.Now() - p.seen_s <= 0.5;
  };
  std::vector<AnchorSighting> seen, all;
  for (const auto& [tag, pose] : before) {
    if (!fresh(tag)) continue;
    const SeenPiece& p = belief_.pieces().at(tag);
    seen.push_back({pose, p.pose, p.kind == PieceKind::kBlock});
    all.push_back(seen.back());
  }
  for (const auto& [tag, pose] : others) {
    if (!fresh(tag)) continue;
    const SeenPiece& p = belief_.pieces().at(tag);
    all.push_back({pose, p.pose, p.kind == PieceKind::kBlock});
  }
  Pose2 release = ReleaseTarget(target, seen, kRetargetMax_m);
  // beyond the bound one piece's move may be another sighting; two or more alike are the drift
  const std::optional<Pose2> agreed = AgreedDrift(target, all, kDriftAgree_m);
  if (agreed && ((*agreed * target).translation() - target.translation()).norm() > kRetargetMax_m &&
      ((*agreed * target).translation() - release.translation()).norm() > kDriftAgree_m) {
    release = *agreed * target;
    std::vector<int> moved;
    for (const auto& [tag, pose] : held) {
      if (fresh(tag)) continue;
      belief_.mutable_pieces()[tag].pose = *agreed * pose;
      moved.push_back(tag);
    }
    if (drift) *drift = *agreed;
    Confirm(ConfirmKind::kDrift,
            fmt::format("{} placed pieces seen from the stance moved alike since their last "
                        "sighting (the target by {:.3f} m, {:.1f} deg): the estimate drifted; the "
                        "target{} move{} with them",
                        all.size(), (release.translation() - target.translation()).norm(),
                        RadToDeg(agreed->yaw()),
                        moved.empty()
                            ? std::string()
                            : fmt::format(" and pieces {}, unseen now,", fmt::join(moved, ", ")),
                        moved.empty() ? "s" : ""));
  }
  const double moved = (release.translation() - target.translation()).norm();
  if (moved > 0.005)
    Emit("perception", fmt::format("target moved {:.3f} m to {}: the pieces placed, seen again "
                                   "from the stance, show the estimate's drift",
                                   moved, release.ToString()));
  return release;
}

/** The arm's bias as the targets are corrected for it: the running mean of the errors learnt
 * (place_bias_, bias_samples_ samples), its position and its heading each only where they lie
 * beyond kArmBiasSigmas standard errors of the placement's own noise (kArmNoise_m, kArmNoiseRad
 * a sample). Less is what the noise alone gives: a mean of one sample of it, subtracted from
 * every later target, adds that sample's error to all of them (a stacked piece, which no magnet
 * pulls over its support, then lands off by both). */
Pose2 Executor::ArmBias() const {
  if (bias_samples_ == 0) return Pose2();
  const double n = std::sqrt(static_cast<double>(bias_samples_));
  const bool along = place_bias_.translation().norm() > kArmBiasSigmas * kArmNoise_m / n;
  const bool turned = std::abs(place_bias_.yaw()) > kArmBiasSigmas * kArmNoiseRad / n;
  return Pose2(along ? place_bias_.x() : 0.0, along ? place_bias_.y() : 0.0,
               turned ? place_bias_.yaw() : 0.0);
}

/** Places the carried piece (or structure) so that the piece @p ref_tag lands on @p target,
 * standing at @p stance. @returns landed false when it did not land within tolerance (after
 * which the caller re-picks). With a @p blocked_step (a ramp against its ledge), a placement the
 * target's solid refused (the structure would go into the ledge: the robot's estimate has
 * drifted toward it) is retried with the target moved by that step each time, at most
 * kRampBackOffs times (ramp_back_off, with recovery off too). */
Result<Executor::PlaceCheck> Executor::PlaceAt(
    int ref_tag, Pose2 target, Pose2 stance, const std::string& action,
    const std::vector<int>& carried_tags, double tol_m, double tol_rad, Learn learn,
    std::optional<Pose2> blocked_step, const std::function<std::optional<std::string>()>& joint,
    const std::vector<int>& anchors,
    const std::function<std::optional<SameLookTarget>()>& seen_target,
    std::optional<int> sight_first, const std::vector<int>& placed) {
  int turned_stances = 0;  // turned_stance recoveries of this placement
  bool sighted = false;    // sight_first: once a placement
  int restances = 0;       // stances driven to again after stance_drift
  int backed_off = 0;      // ramp_back_off: releases refused into the ledge
  Pose2 drift;             // stance_drift: the estimate's drift taken at this placement
  // stance_drift: the stance moves with the drift the placed pieces show, as the target did;
  // @returns whether it moved beyond the arm's slack (then it is driven to again)
  const auto follow = [&](const std::optional<Pose2>& step) {
    if (!step) return false;
    drift = *step * drift;
    const Pose2 moved = *step * stance;
    const bool far = (moved.translation() - stance.translation()).norm() > kStanceSlack_m;
    stance = moved;
    return far;
  };
  for (int attempt = 0;; ++attempt) {
    // the piece carried kStance_m ahead hides its target's neighbourhood from the downward
    // camera at the stance: the neighbour the target is computed from is seen first from
    // kSightBack_m further back, and the target moves with it; the last approach adds only its
    // own odometry error (1 % of scale and 4 mm per sqrt(m) over kSightBack_m: 2-3 mm)
    if (sight_first && !sighted) {
      sighted = true;
      const Pose2 back = stance * Pose2(-kSightBack_m, 0, 0);
      RAMPART_ASSIGN_OR_END(const Reach r, DriveTo(back.translation(), 0.02, back.yaw(), action));
      if (r == Reach::kArrived) {
        std::optional<Pose2> step;
        target = RetargetAtStance(target, {*sight_first}, placed, &step);
        follow(step);
      }
    }
    // the arm reaches 0.035-0.445 m ahead: a stance up to 6 cm off still places the piece
    RAMPART_ASSIGN_OR_END(Reach reach, DriveTo(stance.translation(), 0.02, stance.yaw(), action));
    if (reach == Reach::kNoPath) {
      RAMPART_ASSIGN_OR_END(reach, DriveTo(stance.translation(), 0.06, stance.yaw(), action));
    }
    if (reach != Reach::kArrived) {
      const map::ElevationMap m = WorkingMap();
      const NavGrid g = Grid(m);
      const auto i = m.IndexAt(stance.translation());
      const char* cls = !i                                          ? "outside the map"
                        : g.At(i->x(), i->y()) == NavCell::kBlocked ? "blocked"
                        : g.At(i->x(), i->y()) == NavCell::kUnknown ? "unknown"
                                                                    : "free";
      const std::string why = fmt::format("could not reach the placing stance {} (its cell is {})",
                                          stance.ToString(), cls);
      // the arm places wherever the target lies ahead of it, so a stance as far from the target
      // on another bearing, facing it, serves as well (turned_stance, twice a placement)
      if (turned_stances < 2 && std::string_view(cls) != "free") {
        if (const std::optional<Pose2> alt = TurnedPlaceStance(target, stance, g)) {
          if (Correct(RecoveryKind::kTurnedStance,
                      why + fmt::format(": place from {} instead, as far "
                                        "from the target, facing it",
                                        alt->ToString()),
                      true)) {
            ++turned_stances;
            stance = *alt;
            continue;
          }
        }
      }
      RAMPART_ASSIGN_OR_END(const bool replanned, CorrectReplan(why, attempt < kReplans));
      if (!replanned || attempt >= options_.max_retries)
        return End(Outcome::kFailed, EndReason::kPlaceStanceUnreachable, why, "navigation");
      continue;
    }
    // after sight_first, only that neighbour moves the target (the others were seen with it
    // since, and a wedge's heading, 2-3 deg off from its tag on the incline, turns a target
    // 15 cm away by 5-8 mm)
    std::optional<Pose2> step;
    if (sight_first && sighted) {
      target = RetargetAtStance(target, {*sight_first}, placed, &step);
    } else if (!anchors.empty()) {
      target = RetargetAtStance(target, anchors, placed, &step);
    }
    if (follow(step) && restances < kRestances) {
      ++restances;
      --attempt;  // the same attempt, from the stance the drift moved
      continue;
    }
    RAMPART_ASSIGN_OR_END(const library::Behaviour& b, Ensure(action, "flat", action));
    planner::Place cmd;
    // what the last placements taught about the arm's bias (recovery: mis-calibrated encoders
    // put every piece off by the same amount)
    cmd.target = target * ArmBias().Inverse();
    last_command_ = cmd.target;
    RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(cmd, b.name, action));
    if (st.succeeded()) break;
    if (robot_.State().carried_tag < 0) break;  // released before the failure: it is down
    // act and correct (ramp_back_off): the release refused into the ledge is the measurement
    // that the ledge lies nearer than the estimate has it; the ramp, still held, goes back a
    // step, with recovery off too
    const bool back_off = blocked_step && st.failure == FailureReason::kPlacementBlocked;
    const bool again =
        back_off ? Correct(RecoveryKind::kRampBackOff,
                           fmt::format("{}: set it {:.2f} m back and release it again", st.message,
                                       kRampBackOff_m),
                           backed_off < kRampBackOffs) &&
                       backed_off < kRampBackOffs
                 : Recover(RecoveryKind::kRetryPlace, st.message) && attempt < options_.max_retries;
    if (!again) {
      return End(Outcome::kFailed, EndReason::kPlaceFailed,
                 fmt::format("placing failed: {}", st.message), CategoryOfFailure(st.failure));
    }
    if (back_off) {
      ++backed_off;
      --attempt;  // the same attempt, from a target a step back
      // the stance moves with the target: the arm's reach from it stays the same
      const Pose2 moved = target * *blocked_step;
      stance = moved * target.Inverse() * stance;
      target = moved;
      Emit("note",
           fmt::format("the target was in the way: placing at {} instead", target.ToString()));
    }
    Observe();
  }
  for (int tag : carried_tags) belief_.mutable_pieces()[tag].carried = false;
  // re-perceive: where did it land? (a missed detection is retried with fresh frames)
  Observe();
  auto fresh = [&] {
    const auto it = belief_.pieces().find(ref_tag);
    return it != belief_.pieces().end() && robot_.Now() - it->second.seen_s <= 0.5;
  };
  for (int look = 0; look < 2 && !fresh(); ++look) Observe();
  if (!fresh()) {
    // its tag faces away (a wedge's incline seen from behind) or is hidden: the best estimate
    // of where it is is where it was sent, moved by the arm's bias learnt so far
    SeenPiece& s = belief_.mutable_pieces()[ref_tag];
    s.pose = last_command_ * ArmBias();
    s.sightings = 0;
    Emit("perception",
         fmt::format("placed piece {} not seen afterwards; taken to be at {}", ref_tag,
                     s.pose.ToString()),
         "lost");
    return PlaceCheck{true, false, drift};  // cannot check; go on
  }
  const auto it = belief_.pieces().find(ref_tag);
  // confirm in one frame: the neighbour it is set against, seen in this same look, says where
  // it must be; the target computed from that neighbour's older sighting is off by the drift of
  // the pose estimate since (the joint closes only within the magnets' pull of the neighbour as
  // it truly stands)
  if (seen_target) {
    if (const std::optional<SameLookTarget> now = seen_target()) {
      target = now->target;
      tol_m = now->tol_m;
    }
  }
  const double err = (it->second.pose.translation() - target.translation()).norm();
  double yerr = std::abs(AngleDifference(it->second.pose.yaw(), target.yaw()));
  if (it->second.kind == PieceKind::kBlock)
    yerr = std::abs(std::remainder(it->second.pose.yaw() - target.yaw(), kPi / 2));
  bool landed = err <= tol_m && yerr <= tol_rad;
  // recovery (accept_joint): off its target but flush against its neighbour as seen now; where
  // it stands the magnets put it, not the arm, so nothing is learnt from it
  const std::optional<std::string> joined =
      !landed && options_.recovery && joint ? joint() : std::nullopt;
  if (options_.recovery && !joined &&
      (learn == Learn::kAlways || (learn == Learn::kIfOff && !landed))) {
    // learn the arm's bias from where the piece landed relative to where it was sent
    Pose2 observed = it->second.pose;
    if (it->second.kind == PieceKind::kBlock) {
      const double d = std::remainder(observed.yaw() - last_command_.yaw(), kPi / 2);
      observed = Pose2(observed.translation(), last_command_.yaw() + d);
    }
    const Pose2 e = last_command_.Inverse() * observed;
    // an error this large is no encoder bias (a piece pulled by another's magnets, a
    // structure set down by another piece than thought): not learnt
    if (e.translation().norm() <= 0.06 && std::abs(e.yaw()) <= 0.35) {
      const double w = 1.0 / (++bias_samples_);
      place_bias_ = Pose2(place_bias_.x() + w * (e.x() - place_bias_.x()),
                          place_bias_.y() + w * (e.y() - place_bias_.y()),
                          place_bias_.yaw() + w * AngleDifference(e.yaw(), place_bias_.yaw()));
    }
  }
  EmitEvent({robot_.Now(),
             "piece",
             fmt::format("placed {} at {} (error {:.3f} m, {:.1f} deg)", ref_tag,
                         it->second.pose.ToString(), err, yerr * 180 / kPi),
             std::to_string(ref_tag),
             "placed",
             "",
             -1,
             -1,
             -1,
             {ref_tag}});
  if (joined) landed = Recover(RecoveryKind::kAcceptJoint, *joined);
  return PlaceCheck{landed, true, drift};
}

/** For recovery `accept_joint`: piece @p tag of slot @p k of @p d, placed against its neighbour
 * (slot @p j, piece @p tag_j) and seen off its target, abuts that neighbour as last seen (at
 * or after @p since_s: the caller passes 0, any sighting, when this piece was never picked up
 * again, else the time of its last pick-up, which may have dragged the neighbour along) flush
 * within kJointSeenTol_m and kPlaceTolRad (AbutsFlush): the magnets pulled it there, and the
 * two sightings' errors, or a target set against a sighting since drifted, put it off. Picking it
 * up again would lift the neighbour with it (joined), and the pair is set down by its lowest tag:
 * a piece further on each time (a block 1-3 cm or 9-10 degrees off becomes 7-9 cm off on every
 * retry). A joint that did not hold is caught when the structure is
 * lifted (`rejoin`). @returns the recovery's reason, or nullopt (the neighbour's sighting too
 * old, or the piece not flush against it). */
std::optional<std::string> Executor::JoinedNeighbour(const Design& d, const Pose2& site,
                                                     std::size_t j, int tag_j, std::size_t k,
                                                     int tag, double since_s) const {
  const SeenPiece& n = belief_.pieces().at(tag_j);
  const SeenPiece& p = belief_.pieces().at(tag);
  if (n.sightings == 0 || n.inferred || n.seen_s < since_s) return std::nullopt;
  const Pose2 flush = AgainstNeighbour(d, site, j, tag_j, k, false, 0.0);
  if (!AbutsFlush(p.pose, flush, p.kind == PieceKind::kBlock, kJointSeenTol_m, kPlaceTolRad))
    return std::nullopt;
  return fmt::format(
      "piece {} landed off its target but {:.3f} m from flush against piece {} as seen now: "
      "the magnets joined them; it stays",
      tag, (p.pose.translation() - flush.translation()).norm(), tag_j);
}

/** Recovery (`carry_joined`): piece @p tag of slot @p k, picked up again from against its
 * placed neighbour (slot @p j, piece @p tag_j, the lower tag) and sent to @p target, is seen
 * where the neighbour's slot puts it with the neighbour at @p target (within kJointSeenTol_m):
 * the magnets had joined them, the pair came along, and it was set down by its lowest tag, the
 * neighbour's (planner::Place), a piece further on (a block set 5 cm off a far wedge whose tag
 * faces away ends 9-10 cm off on every retry, the wedge moved along each time). @returns whether
 * the pair is to be placed as one from now on (PlaceJoinedPair); false with recovery off, for a
 * neighbour of a higher tag, or where the piece is not. */
bool Executor::DraggedNeighbour(const Design& d, const Pose2& target, std::size_t j, int tag_j,
                                std::size_t k, int tag) {
  if (tag_j > tag) return false;
  const SeenPiece& p = belief_.pieces().at(tag);
  const Pose2 rel = d.pieces[j].pose.Inverse() * d.pieces[k].pose;
  const Position2 expect = (target * rel).translation();
  const double off = (p.pose.translation() - expect).norm();
  if (off > kJointSeenTol_m) return false;
  return Recover(RecoveryKind::kCarryJoined,
                 fmt::format("piece {} came down {:.3f} m from where piece {} set at its target "
                             "would hold it: the two are joined and were set down by piece {}; "
                             "place the pair by piece {} at its own slot",
                             tag, off, tag_j, tag_j, tag_j));
}

/** For recovery `carry_joined`: places the carried pair of slots @p k and @p j (joined, @p j's
 * the lower tag, by which the pair goes down) with piece @p j at its slot of the site @p site,
 * from @p stance, and checks it within kLooseTol_m and piece @p k flush against it within
 * kJointSeenTol_m (AbutsFlush; an unseen piece @p k is taken to be where the joint holds it).
 * Nothing is learnt of the arm's bias (the pair was grasped by the other piece). */
Result<Executor::PlaceCheck> Executor::PlaceJoinedPair(const Design& d, const Pose2& site,
                                                       std::size_t j, std::size_t k,
                                                       const std::vector<int>& tags,
                                                       const Pose2& stance,
                                                       const std::string& kind) {
  const int tag_j = tags[j], tag = tags[k];
  belief_.mutable_pieces()[tag_j].carried = true;
  const Design::Piece& pj = d.pieces[j];
  const Pose2 target_j =
      site * Pose2(pj.pose.x() + 0.003 * pj.pose.x() / 0.08, pj.pose.y(), pj.pose.yaw());
  RAMPART_ASSIGN_OR_END(const PlaceCheck cj,
                        PlaceAt(tag_j, target_j, stance, "place" + kind, {tag, tag_j}, kLooseTol_m,
                                kPlaceTolRad, Learn::kNever));
  if (!cj.landed) return PlaceCheck{false, cj.seen, cj.drift};
  const SeenPiece& p = belief_.pieces().at(tag);
  const Pose2 flush = AgainstNeighbour(d, site, j, tag_j, k, false, 0.0);
  if (robot_.Now() - p.seen_s > 0.5) {
    SeenPiece& s = belief_.mutable_pieces()[tag];
    s.pose = flush;
    s.sightings = 0;
    return PlaceCheck{true, false, cj.drift};
  }
  const bool ok =
      AbutsFlush(p.pose, flush, p.kind == PieceKind::kBlock, kJointSeenTol_m, kPlaceTolRad);
  return PlaceCheck{ok, true, cj.drift};
}

/** For recovery `turned_stance`: a stance as far from @p target as @p stance, turned about the
 * target by 15-60 degrees (nearest first), facing it, on a free cell of @p g that a path from
 * the robot reaches; nullopt if none. The arm's reach (ahead of the robot, within 20 cm
 * sideways) does not depend on the target's heading. */
std::optional<Pose2> Executor::TurnedPlaceStance(const Pose2& target, const Pose2& stance,
                                                 const NavGrid& g) const {
  const Position2 t = target.translation();
  const Position2 back = stance.translation() - t;
  const Position2 here = robot_.EstimatedPose().pose.translation();
  for (const double deg : {15.0, -15.0, 30.0, -30.0, 45.0, -45.0, 60.0, -60.0}) {
    const double a = DegToRad(deg);
    const Position2 s = t + Eigen::Rotation2Dd(a) * back;
    const map::Index c = g.CellOf(s);
    if (!g.Inside(c.x(), c.y()) || g.At(c.x(), c.y()) != NavCell::kFree) continue;
    double cost = 0;
    if (!PlanPath(g, here, s, 0.02, options_.navigation.unknown_cost, &cost)) continue;
    const Position2 d = t - s;
    return Pose2(s, std::atan2(d.y(), d.x()));
  }
  return std::nullopt;
}

}  // namespace rampart::planner::internal
