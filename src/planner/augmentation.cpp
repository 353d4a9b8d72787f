/** @file
 * The mission executor's augmentation planner: structure and feature.
 */
#include "planner/executor_internal.hpp"
#include "planner/ledge_internal.hpp"

namespace rampart::planner::internal {

/** Size of the environment a feature stands for: the template's nominal size, from its name
 * ("gap-160": 0.160 m), else the middle of its structure's range. */
double Executor::FeatureSize(const std::string& name) {
  const auto dash = name.rfind('-');
  if (dash == std::string::npos) return 0;
  try {
    return std::stod(name.substr(dash + 1)) / 1000.0;
  } catch (const std::exception&) {
    return 0;
  }
}

namespace {
/** The lowest ledge top the shipped ledge templates take (ledge-80's band: from 35 mm, just over
 * the floor band's 30 mm): a region this far above the robot's is a platform to climb onto. */
constexpr double kMinLedgeTop_m = 0.035;

/** Whether the configuration @p r ends in has no more modules than the robot's @p modules: a
 * cluster of three cannot become Proboscis (four), whose climb the library offers whatever the
 * cluster's size. */
bool ModulesSuffice(const library::DesignLibrary& lib, const library::Resolution& r, int modules) {
  if (!r.behaviour) return true;
  const library::Configuration* c = lib.FindConfiguration(r.behaviour->configuration);
  return !c || c->modules <= modules;
}
}  // namespace

/** Chooses feature and structure (paper §III-C: by the augmentation modules seen, the
 * configuration, and the distance from the build point to the goal). */
/** Chooses feature and structure towards the goal's region; when no feature links the robot's
 * region to it (a task that needs two structures: a ramp onto a platform, then a bridge), a
 * structure onto a region a feature links the robot's to, whose feature lies nearer the goal
 * than the robot: the next round goes on from there. */
std::optional<Executor::Plan> Executor::Choose(int snap_index, const Position2& goal, NoPlan* why) {
  const CharacterizationSnapshot& s = result_.characterizations[snap_index];
  unbridged_.clear();
  std::optional<Plan> best = ChooseFor(snap_index, goal, s.goal_region, why);
  if (best || s.robot_region == terrain::kNoRegion) return best;
  const double here = (robot_.EstimatedPose().pose.translation() - goal).norm();
  std::set<std::int32_t> tried;
  for (const characterize::FeatureGroup& group : s.result.groups) {
    const characterize::Feature& f = s.result.features[group.members.front()];
    if (f.first_region != s.robot_region || f.second_region == s.goal_region ||
        f.second_region == s.robot_region || tried.count(f.second_region))
      continue;
    if ((f.pose.translation() - goal).norm() > here - 0.2) continue;
    // only a climb onto a platform (a ledge up to a region above the robot's by at least the
    // lowest top a ledge template takes, kMinLedgeTop_m): a gap to a region of the robot's level
    // is as often a gap in the map as in the world. A step a configuration climbs unaided
    // (Proboscis, up to 7 cm) is such a ledge too
    if (setup_.templates[f.template_index].kind != "ledge" ||
        s.regions.regions[f.second_region].height_m - s.regions.regions[s.robot_region].height_m <
            kMinLedgeTop_m)
      continue;
    tried.insert(f.second_region);
    NoPlan w;
    std::optional<Plan> p = ChooseFor(snap_index, goal, f.second_region, &w);
    if (p && (!best || p->score < best->score)) {
      best = p;
      Emit("note", fmt::format("no structure reaches the goal's region {} from the robot's {}: "
                               "first onto region {}, towards the goal",
                               s.goal_region, s.robot_region, f.second_region));
    }
  }
  return best;
}

std::optional<Executor::Plan> Executor::ChooseFor(int snap_index, const Position2& goal,
                                                  std::int32_t target, NoPlan* why) {
  const CharacterizationSnapshot& s = result_.characterizations[snap_index];
  std::optional<Plan> best;
  std::vector<std::string> reasons;
  if (s.robot_region == terrain::kNoRegion || target == terrain::kNoRegion) {
    *why = {NoPlan::Why::kRegionUnknown, false,
            "the robot's or the goal's region is not known on the map", std::nullopt};
    return std::nullopt;
  }
  if (target == s.robot_region) {
    *why = {NoPlan::Why::kSameRegion, false,
            fmt::format("the robot and the goal are both in region {}: nothing lies between "
                        "them to augment, yet no way was found on the map",
                        target),
            std::nullopt};
    return std::nullopt;
  }
  bool any_feature = false;
  bool sides_meet = false;  // a gap feature measured less than a cell wide
  std::optional<Pose2> meet_axis;
  // one feature per group of equivalent ones (same template, same regions): its best match
  for (const characterize::FeatureGroup& group : s.result.groups) {
    const std::size_t fi = group.members.front();
    const characterize::Feature& f = s.result.features[fi];
    const characterize::Template& t = setup_.templates[f.template_index];
    if (!FeatureLeads(f, t.kind, s.robot_region, target)) continue;
    const bool forward = f.first_region == s.robot_region;  // else the gap is met from its far end
    any_feature = true;
    Pose2 pose(f.pose.translation(), forward ? f.pose.yaw() : f.pose.yaw() + kPi);
    double size = FeatureSize(f.template_name);
    if (t.kind == "gap") {
      // measure the gap on the map along the feature's axis: from the last known cell level
      // with the robot's side to the first known cell level with the goal's side
      // the template's best match may cross the gap obliquely (its cells fit a diagonal as
      // well): turn the axis to where the gap is narrowest, i.e. across its edges
      const double yaw0 = pose.yaw();
      double best_width = std::numeric_limits<double>::infinity();
      Pose2 across = pose;
      for (int k = -9; k <= 9; ++k) {
        const Pose2 axis(pose.translation(), pose.yaw() + k * 5.0 * kPi / 180.0);
        const auto w = MeasureGap(s, axis, target);
        if (w && w->first < best_width - 1e-9) {
          best_width = w->first;
          across = axis;
        }
      }
      pose = across;
      // then square it to the edges the map shows (a line fit to each edge, finer than the
      // 5 degree steps), so that the structure crosses the gap the shortest way
      pose = SquareToEdges(s, pose, target);
      if (const auto m = MeasureGap(s, pose, target)) {
        Emit("perception",
             fmt::format("{} measured {:.3f} m wide along its axis, turned {:.1f} deg square to "
                         "its edges (template nominal {:.3f} m)",
                         f.template_name, m->first, AngleDifference(pose.yaw(), yaw0) * 180 / kPi,
                         size),
             "detected");
        if (m->first < s.map.resolution()) {
          // the two sides meet on the map along the axis: whatever matched the template, no
          // gap lies there to bridge (a structure generator would refuse a width of 0)
          reasons.push_back(
              fmt::format("the gap of {} at {} measures {:.2f} m on the map: no "
                          "gap to bridge there",
                          f.template_name, pose.ToString(), m->first));
          sides_meet = true;
          if (!meet_axis) meet_axis = pose;
          continue;
        }
        size = m->first;
        pose = Pose2(pose * Position2(m->second, 0.0), pose.yaw());
        fresh_wider_m_ = std::max(fresh_wider_m_, m->first);
        // recovery: a bridge set near where the tables' side edges end is set off them by the
        // estimate's drift, and the crossing leaves its side
        if (const auto slid = AwayFromSideEdges(s, pose, target, f.template_name)) {
          pose = slid->first;
          size = std::max(size, slid->second);
        }
        if (min_gap_m_ && *min_gap_m_ > size) {
          // a fresh look never narrows the gap measured before: a bridge chosen too short
          // falls in, one chosen longer still rests on both sides
          Emit("perception",
               fmt::format("{} taken {:.3f} m wide, as measured before", f.template_name,
                           *min_gap_m_),
               "detected");
          size = *min_gap_m_;
        }
      } else {
        // the template's nominal size is only the middle of a range: a bridge chosen by it may
        // be as long as the gap and fall in
        reasons.push_back(fmt::format("the gap of {} at {} could not be measured on the map",
                                      f.template_name, pose.ToString()));
        continue;
      }
    }
    if (t.kind == "ledge" && target >= 0 && s.robot_region >= 0) {
      // the ledge's height on the map: the goal region's level above the robot's
      const double h =
          s.regions.regions[target].height_m - s.regions.regions[s.robot_region].height_m;
      Emit("perception",
           fmt::format("{} measured {:.3f} m high (template nominal {:.3f} m)", f.template_name, h,
                       size),
           "detected");
      size = h;
      const double top = s.regions.regions[target].height_m;
      // the best match may meet the edge obliquely: FitLedgeEdge fits a line to the edge where
      // parallel rays across it first meet the top and turns the axis square to it; first_top
      // is its central ray alone, for a drawer's axis the fit may not turn
      auto first_top = [&](const Pose2& ray) { return FirstTopAlong(s.map, ray, top, 0.50); };
      // slide along the edge to in front of the goal, where the edge continues there, then fit
      Pose2 across = pose;
      const double lateral = std::clamp((pose.Inverse() * goal).y(), -0.6, 0.6);
      // a platform's ledge (no landmark: not a drawer) is climbed where its top continues
      // kLedgeRoom_m to each side (RoomOnTop): slid to its corner nearest the goal, the robot
      // climbed into that corner, with the drop 3-10 cm ahead and beside it, and found no way
      // round to the pieces lying there. The slide is tried every kLedgeSlide_m: the room
      // between a corner and the pieces lying on the top may be a few centimetres long. A
      // drawer takes the first edge fitted of five quarter steps (its axis is the fronts'
      // normal below, whatever the slide).
      if (ledge_landmark_) {
        for (const double fr : {1.0, 0.75, 0.5, 0.25, 0.0}) {
          if (const auto e = FitLedgeEdge(s.map, pose * Pose2(0.0, fr * lateral, 0.0), top)) {
            across = *e;
            break;
          }
        }
      } else {
        // the point must lead onto the region chosen: a platform of the same height beyond a gap
        // narrower than RoomOnTop's rays see (a few centimetres) is another region, and its
        // walls stand where the slide towards a goal on it would climb; then no slide
        auto onto = [&](const std::optional<Pose2>& e) {
          return e && s.regions.RegionAt(*e * Position2(0.10, 0.0)) == target;
        };
        std::optional<Pose2> e =
            LedgeClimbPoint(s.map, pose, lateral, top, kLedgeSlide_m, kLedgeRoom_m);
        if (e && !onto(e) && lateral != 0.0) {
          const std::optional<Pose2> here =
              LedgeClimbPoint(s.map, pose, 0.0, top, kLedgeSlide_m, kLedgeRoom_m);
          if (onto(here)) e = here;
        }
        if (e) across = *e;
      }
      if (climb_yaw_) {
        // a drawer is climbed square to the fronts, into its open end in front of the goal
        // (not at its side, which the best match may meet as well): the axis along the fronts'
        // normal through the goal, turned by the edge's fit only within 8 degrees
        const Pose2 at(goal, *climb_yaw_);
        const std::optional<Pose2> e = FitLedgeEdge(s.map, at, top);
        if (e && std::abs(AngleDifference(e->yaw(), *climb_yaw_)) <= DegToRad(8)) {
          across = *e;
        } else if (const auto x = first_top(at * Pose2(-0.25, 0.0, 0.0))) {
          across = Pose2(at * Position2(*x - 0.25 + s.map.resolution() / 2, 0.0), at.yaw());
        }
      }
      if (across.translation() != pose.translation()) {
        Emit("perception",
             fmt::format("{} edge at {} (best match {})", f.template_name, across.ToString(),
                         pose.ToString()),
             "detected");
        pose = across;
      }
    }
    // can the robot do it unaided (library, paper §III-C)? then no structure is needed here
    const library::Environment here =
        t.kind == "gap" ? Env("gap", "width_m", size) : Env("ledge", "height_m", size);
    const library::Resolution r = setup_.library.Resolve(
        configuration_, Requirement(t.kind == "gap" ? "cross" : "climb"), here);
    if (r.kind != library::Resolution::Kind::kNone && ModulesSuffice(setup_.library, r, modules_)) {
      // a ledge the library climbs (climbUpLedge): climbed unaided, preferred to any structure
      if (t.kind == "ledge") {
        const double score = (pose.translation() - goal).norm() - 1.0 - 0.1 * f.score +
                             (r.kind == library::Resolution::Kind::kReconfigure ? 0.5 : 0.0);
        if (!best || score < best->score)
          best = Plan{nullptr, static_cast<int>(fi), pose, {}, score, true, size};
      } else {
        reasons.push_back(fmt::format(
            "the library crosses the {:.3f} m gap of {} unaided, which the executor does not "
            "do yet",
            size, f.template_name));
      }
      continue;
    }
    // structures for a feature of this size from the pieces seen: the library's, and one
    // generated for the measured size (DesignRamp / DesignBridge)
    library::Materials have;
    have.blocks = Available(PieceKind::kBlock);
    have.wedges = Available(PieceKind::kWedge);
    have.geometry = setup_.library.pieces();
    std::vector<const Design*> candidates;
    for (const library::Structure* st : setup_.structures.CandidatesFor(t.kind, size, have))
      candidates.push_back(&designs_.emplace_back(FromLibrary(*st, false)));
    try {
      const library::Structure g =
          t.kind == "gap" ? library::DesignBridge(size, have) : library::DesignRamp(size, have);
      candidates.push_back(&designs_.emplace_back(FromLibrary(g, true)));
    } catch (const InputError& e) {
      reasons.push_back(fmt::format(
          "no {} can be generated for {:.3f} m from {} wedges and {} "
          "blocks: {}",
          t.kind == "gap" ? "bridge" : "ramp", size, have.wedges, have.blocks, e.what()));
    }
    // a measured gap no structure of the pieces serves: recalibrate_camera may measure it again
    if (t.kind == "gap" && candidates.empty()) unbridged_.push_back(UnbridgedGap{pose, size});
    for (const Design* dp : candidates) {
      const Design& d = *dp;
      // a bridge must rest on both sides: its length beyond the measured gap, shared by the
      // two edges, at least the library's minimum support (a bridge as long as the gap falls).
      // CandidatesFor and DesignBridge already keep to it; this checks what they offered.
      if (d.kind == "bridge" && t.kind == "gap" &&
          (d.length_m - size) / 2 < library::kMinBridgeSupport_m - 1e-9) {
        reasons.push_back(fmt::format(
            "{} ({:.3f} m long) would rest {:.3f} m on each side of "
            "the {:.3f} m gap, less than {:.3f} m",
            d.name, d.length_m, (d.length_m - size) / 2, size, library::kMinBridgeSupport_m));
        continue;
      }
      // the configuration must be able to use it
      const library::Environment use_env = d.kind == "bridge"
                                               ? Env("bridge", "length_m", d.length_m)
                                               : Env("ramp", "incline_deg", d.incline_deg);
      const library::Resolution ur =
          setup_.library.Resolve(configuration_, Requirement(d.use_action), use_env);
      if (ur.kind == library::Resolution::Kind::kNone) {
        reasons.push_back(fmt::format("{}: {}", d.name, ur.reason));
        continue;
      }
      std::vector<int> tags;
      if (!AssignPieces(d, &tags)) {
        reasons.push_back(fmt::format("{} needs {} wedges and {} blocks; seen {} and {}", d.name,
                                      d.Count(PieceKind::kWedge), d.Count(PieceKind::kBlock),
                                      Available(PieceKind::kWedge), Available(PieceKind::kBlock)));
        continue;
      }
      // an assembly site where every piece and stance of the plan is on ground the robot can
      // stand on, and a stance from which to place the structure on the feature
      std::string no_site;
      if (!SiteFor(d, tags, pose, &no_site)) {
        reasons.push_back(no_site);
        continue;
      }
      // build point: where the structure goes; its distance to the goal, plus the carrying
      const double to_goal = (pose.translation() - goal).norm();
      double carry = 0;
      for (int tag : tags)
        carry += (belief_.pieces().at(tag).pose.translation() - pose.translation()).norm();
      // a generated structure equal in pieces to a library one loses the tie to it
      const double score =
          to_goal + 0.25 * carry + (ur.kind == library::Resolution::Kind::kReconfigure ? 0.5 : 0) +
          0.01 * static_cast<double>(d.pieces.size()) - 0.1 * f.score + (d.generated ? 0.001 : 0.0);
      if (!best || score < best->score)
        best = Plan{&d, static_cast<int>(fi), pose, tags, score, false, size};
    }
  }
  if (!best) {
    if (!any_feature) {
      std::vector<std::string> names;
      for (const characterize::Template& t : setup_.templates) names.push_back(t.name);
      *why = {NoPlan::Why::kNoFeature, false,
              fmt::format("no feature links the robot's region {} to the goal's region {}: none "
                          "of the templates ({}) matches what lies between them, so no "
                          "structure of the library applies",
                          s.robot_region, target, fmt::join(names, ", ")),
              std::nullopt};
    } else {
      *why = {NoPlan::Why::kNoStructure, sides_meet,
              reasons.empty()
                  ? "no structure of the library fits the features found"
                  : fmt::format("no structure can be built: {}", fmt::join(reasons, "; ")),
              meet_axis};
    }
  }
  return best;
}

/** Where to assemble @p d for the feature at @p feature (ChooseAssemblySite on the current
 * map and grid). @returns nullopt with @p why when no candidate site fits. */
std::optional<Pose2> Executor::ChooseSite(const Design& d, const Pose2& feature,
                                          std::string* why) const {
  const map::ElevationMap m = WorkingMap();
  std::vector<Position2> slots;
  for (const Design::Piece& p : d.pieces) slots.push_back(p.pose.translation());
  return ChooseAssemblySite(m, Grid(m), slots, d.length_m, feature, kStance_m, d.name, why);
}

/** Whether design @p d from pieces @p tags can be built for the feature at @p feature: its
 * pieces already stand assembled, or ChooseSite finds an assembly site; and the stance from
 * which the structure is placed on the feature is not blocked. Else false with @p why. */
bool Executor::SiteFor(const Design& d, const std::vector<int>& tags, const Pose2& feature,
                       std::string* why) const {
  double x_min = 1e9;
  for (const Design::Piece& p : d.pieces) x_min = std::min(x_min, p.pose.x());
  if (d.pieces.size() > 1 && !AssembledSite(d, tags) && !PartlyAssembled(d, tags) &&
      !ChooseSite(d, feature, why))
    return false;
  // by then the pieces of @p tags have been lifted: their cells are the ground they lay on
  map::ElevationMap m = WorkingMap();
  const float z = static_cast<float>(robot_.EstimatedPose().z_m);
  for (int tag : tags) {
    const auto it = belief_.pieces().find(tag);
    if (it == belief_.pieces().end()) continue;
    const map::Index c = m.UncheckedIndexAt(it->second.pose.translation());
    const int r = static_cast<int>(std::ceil(0.07 / m.resolution()));
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const map::Index i(c.x() + dx, c.y() + dy);
        if (m.IsInside(i) && dx * dx + dy * dy <= r * r && std::isfinite(m.at(i))) m.at(i) = z;
      }
    }
  }
  const NavGrid g = Grid(m, tags);
  const Pose2 stance = feature * Pose2(x_min - kStance_m, 0, 0);
  const auto i = m.IndexAt(stance.translation());
  if (!i || g.At(i->x(), i->y()) == NavCell::kBlocked) {
    // the structure may be placed from a turned stance (turned_stance, a correction of the
    // normal loop: PlaceAt takes it with recovery off too), when one is free and reached
    const Pose2 target = feature * Pose2(x_min, 0, 0);
    if (TurnedPlaceStance(target, stance, g)) return true;
    *why = fmt::format("{}: the stance {} from which it would be placed on the feature is {}",
                       d.name, stance.ToString(), i ? "blocked" : "off the map");
    return false;
  }
  return true;
}

/** The frame of structure @p d as it lies, fitted to the pieces in @p poses (tag -> pose, any
 * common frame): FitStructureFrame. */
std::optional<Pose2> Executor::FitDesign(const Design& d, const std::vector<int>& tags,
                                         const std::map<int, Pose2>& poses) {
  std::vector<SlotSighting> sightings;
  for (std::size_t k = 0; k < d.pieces.size(); ++k) {
    const auto it = poses.find(tags[k]);
    if (it == poses.end()) continue;
    sightings.push_back({d.pieces[k].pose, it->second, d.pieces[k].kind == PieceKind::kBlock});
  }
  return FitStructureFrame(sightings);
}

/** Chooses a structure for characterization @p snap (Choose) and, if there is one, marks its
 * feature chosen and builds it. @returns false with @p why when nothing can be built. */
Result<bool> Executor::ChooseAndBuild(int snap, const Position2& goal, NoPlan* why) {
  fresh_wider_m_ = 0.0;
  std::optional<Plan> plan = Choose(snap, goal, why);
  bool measured_fresh = false;
  if (!plan && why->sides_meet && why->meet_axis &&
      remeasured_ < PolicyOf(ConfirmKind::kRemeasureGap).cap) {
    // confirmation: the two sides meet on the map along the axis of a gap feature, yet the
    // terrain keeps them two regions (no footprint crosses there): a strip of cells level with
    // both sides lies across the gap, where the robot's own footprint at an edge met obliquely,
    // frames minutes apart or the inpainting closed it. The gap is seen again in fresh frames
    // from before it (no footprint, no old frame in them) before the verdict that nothing
    // lies there to bridge is drawn
    Plan look;
    look.pose = *why->meet_axis;
    RAMPART_ASSIGN_OR_END(const std::optional<int> fresh, RemeasureGap(look, snap, goal));
    if (fresh) {
      NoPlan fresh_why;
      plan = Choose(*fresh, goal, &fresh_why);
      if (plan) {
        Emit("note", fmt::format("the fresh look measures the gap {:.3f} m wide where the "
                                 "map's sides met: {} at {}",
                                 plan->size_m, plan->design ? plan->design->name : "no structure",
                                 plan->pose.ToString()));
        snap = *fresh;
        measured_fresh = true;
      } else {
        *why = fresh_why;
      }
    }
  }
  if (!plan) return false;
  // the widest any feature of this map measured the gap: the features linking the same two
  // regions measure one gap, and the map reads a gap narrower, never wider, than it is where
  // frames minutes apart and the robot's own footprint close its edge cells
  const double map_widest_m = fresh_wider_m_;
  gap_look_.reset();
  if (plan->design && plan->design->kind == "bridge" && !measured_fresh &&
      remeasured_ < PolicyOf(ConfirmKind::kRemeasureGap).cap) {
    // recovery: the gap's width decides the bridge, and the map it was measured on mixes
    // frames from poses minutes apart (and the robot's own footprint at the edge): measure it
    // again in fresh frames from one viewpoint before building
    RAMPART_ASSIGN_OR_END(const std::optional<int> fresh, RemeasureGap(*plan, snap, goal));
    if (fresh) {
      NoPlan fresh_why;
      min_gap_m_ = plan->size_m;
      fresh_wider_m_ = 0.0;
      std::optional<Plan> again = Choose(*fresh, goal, &fresh_why);
      min_gap_m_.reset();
      // the fresh look samples the near edge more sparsely (its table is seen at a grazing
      // angle from 0.7 m): it decides only when it shows the gap wider by more than that
      if (again && again->design && again->size_m > plan->size_m + kGapRemeasureTol_m) {
        Emit("note",
             fmt::format("re-measured {:.3f} m wide (was {:.3f} m): {} across the gap "
                         "at {} (was {} at {})",
                         again->size_m, plan->size_m, again->design->name, again->pose.ToString(),
                         plan->design->name, plan->pose.ToString()));
        plan = again;
        snap = *fresh;
      } else if (!again && fresh_wider_m_ > plan->size_m + kGapRemeasureTol_m) {
        // the two looks disagree and the fresh one fits no bridge (its own table's edge
        // unseen, say): the gap may be wider than the first look says, so the longest bridge
        // the pieces allow that rests on both sides of a gap kGapDoubt_m wider
        min_gap_m_ = plan->size_m + kGapDoubt_m;
        NoPlan doubt_why;
        std::optional<Plan> longer = Choose(snap, goal, &doubt_why);
        min_gap_m_.reset();
        Emit("note", fmt::format("the fresh look measured {:.3f} m against {:.3f} m and fits "
                                 "no bridge ({}): {}",
                                 fresh_wider_m_, plan->size_m, fresh_why.text,
                                 longer && longer->design
                                     ? fmt::format("{} for a gap up to {:.3f} m instead of {}",
                                                   longer->design->name, plan->size_m + kGapDoubt_m,
                                                   plan->design->name)
                                     : "keeping " + plan->design->name));
        if (longer && longer->design) plan = longer;
      } else if (!again && map_widest_m > plan->size_m + kGapRemeasureTol_m) {
        // the fresh look decides nothing, and the first map's features disagree on the gap:
        // as for two looks that disagree, the longest bridge the pieces allow that rests on
        // both sides of a gap kGapDoubt_m wider, when it is longer than the one chosen
        min_gap_m_ = plan->size_m + kGapDoubt_m;
        NoPlan doubt_why;
        std::optional<Plan> longer = Choose(snap, goal, &doubt_why);
        min_gap_m_.reset();
        const bool take =
            longer && longer->design && longer->design->length_m > plan->design->length_m + 1e-9;
        Emit("note",
             fmt::format("the fresh look gave no plan ({}), and the map's features measured the "
                         "gap up to {:.3f} m against {:.3f} m: {}",
                         fresh_why.text, map_widest_m, plan->size_m,
                         take ? fmt::format("{} for a gap up to {:.3f} m instead of {}",
                                            longer->design->name, plan->size_m + kGapDoubt_m,
                                            plan->design->name)
                              : "keeping " + plan->design->name));
        if (take) plan = longer;
      } else {
        Emit("note", fmt::format("the fresh look {}: keeping {} for the {:.3f} m gap",
                                 again ? fmt::format("measured {:.3f} m", again->size_m)
                                       : "gave no plan (" + fresh_why.text + ")",
                                 plan->design->name, plan->size_m));
      }
    }
  }
  // recovery: a bridge at its limit on a gap the camera may read too wide
  snap = RecalibrateBeforeBuilding(snap, goal, &*plan);
  result_.characterizations[snap].chosen_feature = plan->feature;
  if (plan->unaided) {
    RAMPART_RETURN_IF_ENDED(ClimbUnaided(*plan, snap));
  } else {
    RAMPART_RETURN_IF_ENDED(Build(*plan, snap, goal));
  }
  return true;
}

bool RoomOnTop(const map::ElevationMap& m, const Pose2& edge, double top_z, double room_m) {
  auto first_top = [&](double side) {
    return FirstTopAlong(m, edge * Pose2(-0.25, side, 0.0), top_z, 0.50);
  };
  const std::optional<double> mid = first_top(0.0);
  if (!mid) return false;
  for (double o = 0.05; o <= room_m + 1e-9; o += 0.05) {
    for (const double side : {-o, o}) {
      const std::optional<double> x = first_top(side);
      if (!x || std::abs(*x - *mid) > 0.04) return false;
    }
  }
  // and the way the climb lands on is clear: no known cell of the top's first 0.4 m, 10 cm to
  // either side of the axis, stands 4 cm above it (a piece lying there stops the climb as a
  // ledge of its height)
  for (double x = 0.0; x <= 0.40 + 1e-9; x += m.resolution()) {
    for (double y = -0.10; y <= 0.10 + 1e-9; y += m.resolution()) {
      const auto i = m.IndexAt(edge * Position2(*mid - 0.25 + x, y));
      if (!i) continue;
      const float z = m.at(*i);
      if (std::isfinite(z) && z > top_z + 0.04) return false;
    }
  }
  return true;
}

std::optional<Pose2> LedgeClimbPoint(const map::ElevationMap& m, const Pose2& pose,
                                     double lateral_m, double top_z, double step_m, double room_m,
                                     bool* roomy) {
  if (roomy) *roomy = false;
  const int n = step_m > 0 ? static_cast<int>(std::ceil(std::abs(lateral_m) / step_m)) : 0;
  std::optional<Pose2> cornered;
  // goal-ward first: the farthest slide, then back toward the match
  for (int k = n; k >= 0; --k) {
    const double slide = n > 0 ? lateral_m * k / n : 0.0;
    const std::optional<Pose2> e = FitLedgeEdge(m, pose * Pose2(0.0, slide, 0.0), top_z);
    if (!e) continue;
    if (RoomOnTop(m, *e, top_z, room_m)) {
      if (roomy) *roomy = true;
      return e;
    }
    if (!cornered) cornered = e;
  }
  return cornered;
}

}  // namespace rampart::planner::internal
