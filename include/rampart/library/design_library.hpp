/** @file
 * The robot design library (paper §III-C; Jing, Tosun, Campbell, Kress-Gazit, Yim, IROS 2016 and
 * Autonomous Robots 2018): what the SMORES-EP cluster can be (configurations with their capability
 * limits), what each configuration can do (behaviours with properties and the environments they
 * work in), how it changes shape (reconfigurations with a cost), and what the actions of a task
 * require.
 *
 * Matching (Jing et al.): a behaviour satisfies an action requirement when
 *  - its properties include every required property, and
 *  - its environment covers every required environment value: the `type` and every parameter the
 *    requirement names. An entry value covers a required value when it is the same value, a range
 *    [lo, hi] containing the required number or range, or a choice set that is a superset of the
 *    required choice (a required word is a one-element choice). A parameter the requirement names
 *    and the entry does not is NOT covered (the entry makes no promise about it).
 *
 * The planner (issue 7) resolves each controller action with Resolve(): a behaviour of the current
 * configuration; else the cheapest chain of reconfigurations to a configuration that has one; else
 * nothing, which it must read as "augment the environment" (the structure library, structure.hpp).
 *
 * The YAML format (docs/library.md has the whole shipped file):
 * @code
 *   name: smores-ep
 *   module: {name: SMORES-EP, side_m: 0.08, mass_kg: 0.473, joints: 4, magnet_faces: 4,
 *            magnet_force_n: 90}
 *   pieces: {block: {side_m: 0.08, mass_kg: 0.162}, wedge: {rise_m: 0.08, run_m: 0.08,
 *            width_m: 0.08, mass_kg: 0.142}}
 *   configurations:
 *     - {name: Car, modules: 3, footprint_m: [0.25, 0.10], max_step_m: 0.015, max_slope_deg: 20,
 *        max_gap_m: 0.03}
 *   behaviours:
 *     - {name: climbRamp, configuration: Car, properties: [climb, climbRamp],
 *        environment: {type: ramp, incline_deg: [0, 45]}}
 *   reconfigurations:
 *     - {from: Car, to: Proboscis, cost_s: 60}
 *   actions:
 *     climb_drawer: {properties: [climb], environment: {type: ledge}}
 * @endcode
 * Values in environments: a number, a word, `[lo, hi]` (a range of numbers) or `[a, b, …]` (a
 * choice of words).
 */
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rampart/common/error.hpp"
#include "rampart/terrain/regions.hpp"

namespace rampart::library {

/**
 * The most entries of each list a design library file may have. The reader checks every new name
 * against the earlier ones and Resolve() searches configurations × behaviours × reconfigurations,
 * so the cost grows with the square of these counts; the shipped library has 7 configurations,
 * 22 behaviours, 7 reconfigurations and 14 action requirements. Beyond a limit the reader stops
 * at the first entry too many: `FILE:LINE:COL: 'behaviours' lists more than 1000 entries (limit
 * 1000, library::kMaxLibraryEntries)`.
 */
inline constexpr int kMaxLibraryEntries = 1000;

/** A value of an environment parameter (Jing et al.'s matching). Value type. */
struct Value {
  enum class Kind { kNumber, kWord, kRange, kChoice };
  Kind kind = Kind::kWord;
  double lo = 0.0;              ///< kNumber: the number; kRange: the lower end
  double hi = 0.0;              ///< kNumber: the number; kRange: the upper end (lo ≤ hi)
  std::set<std::string> words;  ///< kWord: one word; kChoice: the choices

  static Value Number(double v);
  static Value Word(const std::string& w);
  /** @pre lo ≤ hi */
  static Value Range(double lo, double hi);
  static Value Choice(std::set<std::string> words);
  /** "0.16", "ledge", "[0, 0.07]", "{flat, ramp}". */
  std::string ToString() const;
};

/** Whether the library entry value @p entry covers the required value @p required: numbers and
 * ranges by containment, words and choices by superset; a number never covers a word. */
bool Covers(const Value& entry, const Value& required);

/** An environment: its type (a word, or in a library entry a choice of types) and parameters such
 * as `height_m` or `incline_deg`. An absent type means "any" in a requirement. */
struct Environment {
  std::optional<Value> type;
  std::map<std::string, Value> parameters;

  /** "ledge (height_m = 0.16)". */
  std::string ToString() const;
};

/** Whether @p entry covers every value @p required names. */
bool Covers(const Environment& entry, const Environment& required);

/** One SMORES-EP module (paper §III-B). */
struct Module {
  std::string name = "SMORES-EP";
  double side_m = 0.080;
  double mass_kg = 0.473;
  int joints = 4;
  int magnet_faces = 4;
  double magnet_force_n = 90.0;
};

/** The passive augmentation modules (paper §III-B): an 80 mm block and a 45° wedge. */
struct PieceGeometry {
  double block_side_m = 0.080;
  double block_mass_kg = 0.162;
  double wedge_rise_m = 0.080;   ///< height of the tall (magnet) face
  double wedge_run_m = 0.080;    ///< length of the base along the incline's direction
  double wedge_width_m = 0.080;  ///< across the incline
  double wedge_mass_kg = 0.142;
};

/** A shape the cluster can take, with what it can drive over unaided. */
struct Configuration {
  std::string name;
  int modules = 1;                  ///< SMORES-EP modules in the cluster
  double footprint_length_m = 0.1;  ///< along its driving direction
  double footprint_width_m = 0.1;
  double max_step_m = 0.015;    ///< highest step driven over unaided
  double max_slope_rad = 0.35;  ///< steepest terrain slope driven unaided
  double max_gap_m = 0.03;      ///< widest gap crossed unaided
  std::string description;
  SourceLocation where;
};

/** A behaviour of one configuration. */
struct Behaviour {
  std::string name;
  std::string configuration;
  std::set<std::string> properties;
  Environment environment;
  std::string description;
  SourceLocation where;
};

/** A predefined reconfiguration (a sequence of dock and undock steps) between two configurations.
 */
struct Reconfiguration {
  std::string from;
  std::string to;
  double cost_s = 60.0;  ///< time it takes, seconds
  SourceLocation where;
};

/** What an action of a task requires of a behaviour. */
struct ActionRequirement {
  std::string action;
  std::set<std::string> properties;
  Environment environment;  ///< the environment the action is expected in (may be empty: any)
  SourceLocation where;     ///< empty for a default requirement
};

/** How an action can be carried out from a configuration (Resolve()). */
struct Resolution {
  enum class Kind {
    kBehaviour,    ///< the current configuration has a behaviour
    kReconfigure,  ///< reconfigure along `path`, then run `behaviour`
    kNone,         ///< no configuration can: augment the environment, or give up
  };
  Kind kind = Kind::kNone;
  const Behaviour* behaviour = nullptr;
  std::vector<const Reconfiguration*> path;  ///< kReconfigure: in order
  double cost_s = 0.0;                       ///< sum of the path's costs
  std::string reason;                        ///< kNone: why, for the user
};

/** The robot design library. Value type; pointers it returns point into it. */
class DesignLibrary {
 public:
  /**
   * Reads a library file. @throws InputError naming file, line and column for malformed YAML, an
   * unknown key, a duplicate name, a behaviour of an unknown configuration, a reconfiguration from
   * or to nowhere, a reversed or negative range, a non-positive size, a list of more than
   * kMaxLibraryEntries entries, or what the physics forbids (a ramp behaviour in a cluster of fewer
   * than 3 modules, a bridge longer than 480 mm, an incline over 45°; paper §III-B).
   */
  static DesignLibrary Load(const std::filesystem::path& path);
  /** As Load, from text; @p source names it in messages. */
  static DesignLibrary Parse(const std::string& yaml_text, const std::string& source);
  /** ShippedDataDir("RAMPART_LIBRARY_DIR", "library", the source tree's data/library, the
   * configured prefix's share/rampart/library) (rampart/common/data_dir.hpp). */
  static std::filesystem::path ShippedDir();
  /** Load(ShippedDir() / "smores-ep.yaml"). */
  static DesignLibrary LoadShipped();

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const Module& module() const { return module_; }
  const PieceGeometry& pieces() const { return pieces_; }
  const std::vector<Configuration>& configurations() const { return configurations_; }
  const std::vector<Behaviour>& behaviours() const { return behaviours_; }
  const std::vector<Reconfiguration>& reconfigurations() const { return reconfigurations_; }
  const std::vector<ActionRequirement>& actions() const { return actions_; }

  /** The configuration called @p name, or nullptr. */
  const Configuration* FindConfiguration(const std::string& name) const;

  /** The requirement of @p action: its `actions:` entry, else the property of the same name in any
   * environment. */
  ActionRequirement Requirement(const std::string& action) const;

  /**
   * The requirement an action has in the environment the robot is in: @p requirement with the
   * environment's type and parameters overriding its own (a ramp built at a ledge makes "climb" an
   * action in a ramp environment).
   */
  static ActionRequirement InEnvironment(const ActionRequirement& requirement,
                                         const Environment& environment);

  /** Whether @p behaviour satisfies @p requirement (see the file comment). */
  static bool Satisfies(const Behaviour& behaviour, const ActionRequirement& requirement);

  /** Behaviours of @p configuration that satisfy @p requirement in @p environment, in file order.
   */
  std::vector<const Behaviour*> FindBehaviours(const std::string& configuration,
                                               const ActionRequirement& requirement,
                                               const Environment& environment = {}) const;
  /** The first of FindBehaviours, or nullptr. */
  const Behaviour* FindBehaviour(const std::string& configuration,
                                 const ActionRequirement& requirement,
                                 const Environment& environment = {}) const;

  /** The cheapest chain of reconfigurations (Dijkstra over costs) from @p from to another
   * configuration with a behaviour satisfying the requirement; kReconfigure, or kNone. */
  Resolution FindReconfiguration(const std::string& from, const ActionRequirement& requirement,
                                 const Environment& environment = {}) const;

  /** Behaviour of the current configuration, else reconfiguration, else kNone with the reason. */
  Resolution Resolve(const std::string& configuration, const ActionRequirement& requirement,
                     const Environment& environment = {}) const;

  /**
   * The actions among @p actions that no behaviour of any configuration can satisfy in any
   * environment (their properties are nowhere), which a task compiled against this library forbids
   * (`always not action`, DESIGN.md). An action whose properties exist but not in the required
   * environment is not impossible: augmentation may change the environment.
   */
  std::set<std::string> ImpossibleActions(const std::vector<std::string>& actions) const;

  /** Notes about the contents that are legal but probably unintended: a configuration no
   * reconfiguration reaches, a configuration without behaviours, an action no behaviour
   * satisfies. */
  std::vector<std::string> Check() const;

  /** A summary: the module, configurations with limits, behaviours, reconfigurations, actions. */
  std::string Describe() const;

  /** The capability record terrain segmentation needs (rampart/terrain/regions.hpp): max step and
   * slope, footprint radius = half the narrower footprint side. @throws InputError if unknown. */
  terrain::RobotCapability Capability(const std::string& configuration) const;

 private:
  static DesignLibrary ParseUnchecked(const std::string& yaml_text, const std::string& source);

  std::string name_;
  std::string source_;
  Module module_;
  PieceGeometry pieces_;
  std::vector<Configuration> configurations_;
  std::vector<Behaviour> behaviours_;
  std::vector<Reconfiguration> reconfigurations_;
  std::vector<ActionRequirement> actions_;
};

/** The capability record of a configuration (see DesignLibrary::Capability). */
terrain::RobotCapability ToCapability(const Configuration& configuration);

}  // namespace rampart::library
