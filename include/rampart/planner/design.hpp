/** @file
 * What the robot can be, do and build, as the planner resolves actions against it (paper §III-C,
 * after Jing et al.): configurations with behaviours, each behaviour satisfying a property in an
 * environment type with numeric limits; reconfigurations between configurations; and structures
 * s = {F, A} (a feature template kind and size, an assembly plan of construction actions, a bill of
 * materials, where the pieces go relative to the feature's pose).
 *
 * Issue 5's `library` module will read these from YAML files; until it lands, the planner carries
 * the SMORES-EP library of the paper in code (DefaultDesignLibrary) with the same matching rule: a
 * behaviour satisfies an action when its property is the action's and its environment type is the
 * current one with every required value within the behaviour's range.
 */
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rampart/common/geometry.hpp"
#include "rampart/planner/belief.hpp"

namespace rampart::planner {

/** A behaviour of a configuration (paper: a library entry with properties and environment types).
 */
struct Behaviour {
  std::string name;         ///< e.g. "crossBridge"
  std::string property;     ///< the action it satisfies: drive, pickUp, place, climbRamp, …
  std::string environment;  ///< flat, ramp, bridge, gap, ledge, drawer
  double max_value = 0.0;   ///< environment size limit (gap width, ledge height, ramp incline)
  int min_modules = 1;
};

struct Configuration {
  std::string name;
  std::vector<Behaviour> behaviours;
};

struct Reconfiguration {
  std::string from, to;
  double cost_s = 45.0;
};

/** One piece of a structure, in the structure's frame (x along the feature's first→second end). */
struct StructurePiece {
  PieceKind kind = PieceKind::kBlock;
  Pose2 pose;     ///< centre; a wedge rises along its +x
  int level = 0;  ///< 0 on the ground, 1 on a block
};

/** A structure the robot can build (paper: s_n = {F_n, A_n}). */
struct StructureDesign {
  std::string name;                       ///< e.g. "bridge-240"
  std::string kind;                       ///< "bridge" or "ramp"
  std::string feature_kind;               ///< the template kind it augments: "gap" or "ledge"
  double min_size_m = 0, max_size_m = 0;  ///< gap widths or ledge heights it serves
  double length_m = 0;                    ///< along x
  std::vector<StructurePiece> pieces;     ///< in placement order
  /** The configuration-level action to use the structure: "crossBridge" or "climbRamp". */
  std::string use_action;
  int Count(PieceKind k) const;
};

struct DesignLibrary {
  std::vector<Configuration> configurations;
  std::vector<Reconfiguration> reconfigurations;
  std::vector<StructureDesign> structures;
  const Configuration* Find(const std::string& name) const;
};

/** The SMORES-EP library of the paper's experiments: Car (drive, climbRamp, crossBridge), Arm
 * (drive, pickUp, place, openDrawer), Proboscis (climbLedge up to 40 mm); reconfigurations
 * Car<->Arm and Car<->Proboscis; bridges of a block between two wedges (240 mm, for gaps up to
 * 200 mm) and of two blocks (320 mm, gaps up to 280 mm), ramps of one wedge (80 mm) and of two
 * wedges on a block (160 mm). No configuration crosses a gap or climbs a ledge higher than 40 mm
 * unaided. */
DesignLibrary DefaultDesignLibrary();

/** The outcome of resolving an action (paper §III-C). */
struct Resolution {
  enum class Kind { kBehaviour, kReconfigure, kAugment, kImpossible };
  Kind kind = Kind::kImpossible;
  std::string configuration;  ///< the configuration to be in
  const Behaviour* behaviour = nullptr;
  std::string reason;
};

/** Resolves @p property in @p environment of size @p value (gap width, ledge height; 0 for flat)
 * from @p current with @p modules modules: a behaviour of the current configuration; else a
 * reconfiguration; else kAugment when the environment is a gap or a ledge (a structure could help);
 * else kImpossible with "no behaviour for action X in environment Y". */
Resolution Resolve(const DesignLibrary& lib, const std::string& current, int modules,
                   const std::string& property, const std::string& environment, double value);

}  // namespace rampart::planner
