/** @file
 * What a task's propositions mean to the executor (paper §III-C: LTLMoP bound each proposition of
 * a structured-English task to a sensor handler or an actuator handler). A task file
 * (rampart::task) declares sensors and actions by name only; the scenario's `bindings:` section
 * says which perception predicate each sensor reads and which skill each action runs:
 * @code
 *   bindings:
 *     sensors:
 *       goal_seen:    {seen: pink zone}      # a pink blob on a surface is in the robot's belief
 *       in_goal_zone: {inside: pink zone}    # the robot is inside the zone's perceived extent
 *       drawer_open:  {done: open_drawer}    # the action's skill has completed
 *     actions:
 *       explore:      {explore: pink zone}   # look around and explore until it is seen
 *       go_to_goal:   {go_to: pink zone}     # drive into it (augmenting the way if needed)
 *       open_drawer:  {open_drawer: 1}       # the drawer under the label, counted from the floor
 *       climb_drawer: {climb_onto: drawer 1} # onto the drawer's contents (augmenting if needed)
 *       inspect:      {inspect: drawer 2}    # look into it with the camera
 * @endcode
 * Objects are `<colour> zone` (a label on a horizontal surface), `<colour> label` (on a vertical
 * face) and `drawer N`. Every sensor and action the task declares must be bound; a name the task
 * does not declare, an unknown predicate or skill, or a malformed object is an InputError naming
 * the scenario file, line and column and the nearest known name.
 */
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "rampart/common/error.hpp"
#include "rampart/task/task.hpp"

namespace rampart::planner {

/** A thing in the world a binding names. */
struct BoundObject {
  enum class Kind { kZone, kLabel, kDrawer };
  Kind kind = Kind::kZone;
  std::string color;  ///< kZone / kLabel: the colour class ("pink")
  int drawer = 0;     ///< kDrawer: counted from the floor, 1-based
  std::string text;   ///< as written
};

/** A sensor proposition's perception predicate. */
struct SensorBinding {
  enum class Kind {
    kSeen,    ///< the object is in the robot's belief (seen often enough)
    kInside,  ///< the robot is inside the zone's perceived extent (InsideZone)
    kDone,    ///< the skill of action `action` has completed
  };
  Kind kind = Kind::kSeen;
  BoundObject object;  ///< kSeen, kInside
  std::string action;  ///< kDone
  SourceLocation where;
};

/** An action proposition's skill. */
struct ActionBinding {
  enum class Kind {
    kExplore,     ///< look around and explore until the object is seen
    kGoTo,        ///< drive into the zone; augment the way when it is not driveable
    kOpenDrawer,  ///< open the drawer (the Arm's openDrawer)
    kClimbOnto,   ///< climb onto the drawer's contents; augment with a ramp when needed
    kInspect,     ///< look into the drawer with the camera
  };
  Kind kind = Kind::kExplore;
  BoundObject object;
  SourceLocation where;
};

struct Bindings {
  std::map<std::string, SensorBinding> sensors;
  std::map<std::string, ActionBinding> actions;
};

/** "seen", "inside", "done". */
const char* SensorBindingName(SensorBinding::Kind kind);
/** "explore", "go_to", "open_drawer", "climb_onto", "inspect". */
const char* ActionBindingName(ActionBinding::Kind kind);

/**
 * Reads a `bindings:` node of the file @p source against the compiled @p task.
 * @throws InputError (file:line:col) for a node that is not a map, an unknown key, a proposition
 * the task does not declare as a sensor (resp. action) — with the nearest declared name —, an
 * unknown predicate or skill (with the nearest one), a malformed object, a `done:` of an action
 * that is not bound, or a sensor or action of the task left unbound (at the section's line).
 */
Bindings ParseBindings(const YAML::Node& node, const std::string& source,
                       const task::CompiledTask& task);

}  // namespace rampart::planner
