#include "rampart/planner/design.hpp"

#include <fmt/format.h>

namespace rampart::planner {

int StructureDesign::Count(PieceKind k) const {
  int n = 0;
  for (const StructurePiece& p : pieces) n += p.kind == k ? 1 : 0;
  return n;
}

const Configuration* DesignLibrary::Find(const std::string& name) const {
  for (const Configuration& c : configurations) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

DesignLibrary DefaultDesignLibrary() {
  DesignLibrary lib;
  // paper §III-B/C and the SMORES-EP code of that period: a ramp needs 3 or more modules; a bridge
  // carries the cluster up to 480 mm; ledges only within the configuration's small limit
  lib.configurations.push_back({"Car",
                                {{"drive", "drive", "flat", 0.0, 1},
                                 {"climbRamp", "climbRamp", "ramp", 0.7854, 3},
                                 {"crossBridge", "crossBridge", "bridge", 0.48, 3},
                                 {"turn", "turn", "flat", 0.0, 1}}});
  lib.configurations.push_back({"Arm",
                                {{"drive", "drive", "flat", 0.0, 1},
                                 {"pickUp", "pickUp", "flat", 0.0, 2},
                                 {"place", "place", "flat", 0.0, 2},
                                 {"openDrawer", "openDrawer", "drawer", 0.0, 2},
                                 {"inspect", "inspect", "flat", 0.0, 1},
                                 {"turn", "turn", "flat", 0.0, 1}}});
  lib.configurations.push_back(
      {"Proboscis",
       {{"climbUpLedge", "climbLedge", "ledge", 0.04, 2}, {"turn", "turn", "flat", 0.0, 1}}});
  lib.reconfigurations = {{"Car", "Arm", 45.0},
                          {"Arm", "Car", 45.0},
                          {"Car", "Proboscis", 45.0},
                          {"Proboscis", "Car", 45.0}};
  using K = PieceKind;
  const double b = 0.08;
  // bridges: the cluster climbs a wedge, crosses the blocks, descends the other wedge
  lib.structures.push_back({"bridge-240",
                            "bridge",
                            "gap",
                            0.0,
                            0.20,
                            3 * b,
                            {{K::kWedge, Pose2(-b, 0, 0), 0},
                             {K::kBlock, Pose2(0, 0, 0), 0},
                             {K::kWedge, Pose2(b, 0, kPi), 0}},
                            "crossBridge"});
  lib.structures.push_back({"bridge-320",
                            "bridge",
                            "gap",
                            0.0,
                            0.28,
                            4 * b,
                            {{K::kWedge, Pose2(-1.5 * b, 0, 0), 0},
                             {K::kBlock, Pose2(-0.5 * b, 0, 0), 0},
                             {K::kBlock, Pose2(0.5 * b, 0, 0), 0},
                             {K::kWedge, Pose2(1.5 * b, 0, kPi), 0}},
                            "crossBridge"});
  lib.structures.push_back({"bridge-400",
                            "bridge",
                            "gap",
                            0.0,
                            0.36,
                            5 * b,
                            {{K::kWedge, Pose2(-2 * b, 0, 0), 0},
                             {K::kBlock, Pose2(-b, 0, 0), 0},
                             {K::kBlock, Pose2(0, 0, 0), 0},
                             {K::kBlock, Pose2(b, 0, 0), 0},
                             {K::kWedge, Pose2(2 * b, 0, kPi), 0}},
                            "crossBridge"});
  // ramps against a ledge whose edge is at x = 0 (the ledge template's centre), rising along +x
  lib.structures.push_back({"ramp-80",
                            "ramp",
                            "ledge",
                            0.04,
                            0.12,
                            b,
                            {{K::kWedge, Pose2(-0.5 * b, 0, 0), 0}},
                            "climbRamp"});
  lib.structures.push_back({"ramp-160",
                            "ramp",
                            "ledge",
                            0.12,
                            0.20,
                            2 * b,
                            {{K::kWedge, Pose2(-1.5 * b, 0, 0), 0},
                             {K::kBlock, Pose2(-0.5 * b, 0, 0), 0},
                             {K::kWedge, Pose2(-0.5 * b, 0, 0), 1}},
                            "climbRamp"});
  lib.structures.push_back({"ramp-240",
                            "ramp",
                            "ledge",
                            0.20,
                            0.28,
                            3 * b,
                            {{K::kWedge, Pose2(-2.5 * b, 0, 0), 0},
                             {K::kBlock, Pose2(-1.5 * b, 0, 0), 0},
                             {K::kBlock, Pose2(-0.5 * b, 0, 0), 0},
                             {K::kWedge, Pose2(-1.5 * b, 0, 0), 1},
                             {K::kBlock, Pose2(-0.5 * b, 0, 0), 1},
                             {K::kWedge, Pose2(-0.5 * b, 0, 0), 2}},
                            "climbRamp"});
  return lib;
}

Resolution Resolve(const DesignLibrary& lib, const std::string& current, int modules,
                   const std::string& property, const std::string& environment, double value) {
  auto satisfies = [&](const Behaviour& bh) {
    if (bh.property != property || bh.environment != environment) return false;
    if (modules < bh.min_modules) return false;
    if (environment != "flat" && environment != "drawer" && value > bh.max_value + 1e-9) {
      return false;
    }
    return true;
  };
  Resolution r;
  if (const Configuration* c = lib.Find(current)) {
    for (const Behaviour& bh : c->behaviours) {
      if (satisfies(bh)) {
        r.kind = Resolution::Kind::kBehaviour;
        r.configuration = current;
        r.behaviour = &bh;
        return r;
      }
    }
  }
  for (const Reconfiguration& rc : lib.reconfigurations) {
    if (rc.from != current) continue;
    const Configuration* c = lib.Find(rc.to);
    if (!c) continue;
    for (const Behaviour& bh : c->behaviours) {
      if (satisfies(bh)) {
        r.kind = Resolution::Kind::kReconfigure;
        r.configuration = rc.to;
        r.behaviour = &bh;
        r.reason = fmt::format("{} has no {} in {}; {} has {}", current, property, environment,
                               rc.to, bh.name);
        return r;
      }
    }
  }
  if (environment == "gap" || environment == "ledge") {
    r.kind = Resolution::Kind::kAugment;
    r.reason = fmt::format(
        "no configuration can {} a {} of {:.3f} m unaided: the environment must be augmented",
        property, environment, value);
    return r;
  }
  r.kind = Resolution::Kind::kImpossible;
  r.reason = fmt::format("no behaviour for action {} in environment {}", property, environment);
  return r;
}

}  // namespace rampart::planner
