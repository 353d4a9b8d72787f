/** @file
 * Generated worlds with known answers (docs/generated-worlds.md): families of scenarios drawn at
 * random within stated ranges from a seed, each stating its ground truth (`expect: complete` or
 * `expect: cannot`, with the reason) worked out from its true geometry and materials.
 *
 * Families:
 *  - gap: two surfaces of one height (0.2 - 1 m) with a gap between them, the robot and zero to six
 *    pieces of each kind on the near one, the goal zone anywhere on the far one;
 *  - ledge: a platform 2 - 30 cm high, pieces on the floor, loose or assembled, the goal on top;
 *  - drawer: a desk with drawers of any heights and contents and a label (the Experiment I task);
 *  - two-structures: a ledge onto platform A, then a gap to platform B (walled on its other sides);
 *  - none: a goal the robot reaches without building.
 *
 * The same family, seed and options give byte-identical scenario text on every platform: every
 * draw comes from rampart::Rng (std::mt19937_64, whose output the C++ standard fixes, with
 * rampart's own distributions) and every number is written rounded (millimetres, tenths of a
 * degree) before the answer is computed from it. A draw the scenario reader rejects, or whose
 * objects leave the room, or whose answer would change within answer_margin_m of its deciding
 * dimension (a gap's width, a ledge's height: a robot measures them to about a centimetre), is
 * drawn again; GeneratedWorld::redraws counts them.
 */
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace rampart::sim {

enum class WorldFamily { kGap, kLedge, kDrawer, kTwoStructures, kNone };

/** "gap", "ledge", "drawer", "two-structures", "none". */
const char* WorldFamilyName(WorldFamily family);
/** Every family, in the order above. */
std::vector<WorldFamily> AllWorldFamilies();
/** @throws InputError naming @p name and the known families. */
WorldFamily ParseWorldFamily(const std::string& name);

/** The ranges worlds are drawn from (defaults: docs/generated-worlds.md) and where they go. */
struct GenerateOptions {
  /** The directory the scenario will be written to: its task files (below) are found from it. */
  std::filesystem::path base_dir;
  std::string gap_task = "experiment2.task";     ///< as written in the scenario; every family
  std::string drawer_task = "experiment1.task";  ///< the drawer family
  double room_m = 6.0;                           ///< every object within a square of this side
  double gap_min_m = 0.02, gap_max_m = 0.50;
  double surface_min_m = 0.20, surface_max_m = 1.0;  ///< the gap family's surface heights
  double ledge_min_m = 0.02, ledge_max_m = 0.30;
  int max_pieces_per_kind = 6;
  /** A world whose answer changes within this much of its deciding dimension is redrawn. */
  double answer_margin_m = 0.01;
  int max_redraws = 2000;  ///< then the ranges are taken to produce no valid world
};

/** @throws InputError naming the option when the ranges cannot produce a world (min above max,
 * a gap or surface wider than the room, a negative count, …). */
void CheckGenerateOptions(const GenerateOptions& options);

/** The world's answer: can the task be completed, and why. */
struct WorldAnswer {
  bool feasible = false;
  std::string reason;
};

struct GeneratedWorld {
  WorldFamily family = WorldFamily::kGap;
  std::uint64_t seed = 0;
  std::string name;  ///< "<family>-<seed>"; the file is <name>.yaml
  std::string yaml;  ///< the scenario, accepted by sim::ParseScenario with base_dir
  WorldAnswer answer;
  int redraws = 0;  ///< draws rejected before this one
};

/**
 * Draws the world of @p family for @p seed. @throws InputError when the options are impossible
 * (CheckGenerateOptions) or max_redraws draws in a row are rejected.
 */
GeneratedWorld GenerateWorld(WorldFamily family, std::uint64_t seed,
                             const GenerateOptions& options);

/** The shipped task files (data/tasks, or share/rampart/tasks installed) the families name. */
std::filesystem::path ShippedTaskDir();

// The rules the answers follow (docs/generated-worlds.md), for the families and their tests.

/**
 * A gap of @p gap_m between two surfaces of one height, crossed by a cluster of three or more
 * modules with @p wedges and @p blocks lying on its side: feasible when narrower than the wheels'
 * 30 mm span (rolled over), or when a bridge of two wedges and k <= blocks blocks, at most 480 mm
 * long (paper §III-B), rests library::kMinBridgeSupport_m on each side of it.
 */
WorldAnswer AnswerGap(double gap_m, int wedges, int blocks);

/** Whether the simulator's climbRamp gets from the top of a ramp of @p wedges 45° wedges
 * (wedges × 80 mm high) onto a surface @p surface_m high: at most 15 mm above the top (the step
 * any cluster drives over; climbRamp lifts the front over none) and at most 20 mm below it (the
 * drop the wheels take as the wedge's 45° slope over their 2 cm window; docs/simulation.md). */
bool RampTopReaches(int wedges, double surface_m);

/**
 * A ledge of @p height_m from the robot's ground: feasible when a configuration of the design
 * library climbs it with @p modules (Proboscis: four modules, up to 7 cm), or when a ramp's top
 * reaches it as climbRamp climbs (RampTopReaches): n = round(h / 80 mm) 45° wedges on stacks of
 * 0 … n−1 blocks, from @p wedges and @p blocks lying loose, or an assembled ramp of
 * @p assembled_wedges wedges (0: none) used whole (its magnets hold it together; the arm carries
 * it as one).
 */
WorldAnswer AnswerLedge(double height_m, int modules, int wedges, int blocks,
                        int assembled_wedges = 0);

/** The drawer family's question (the Experiment I task): open the lowest drawer, climb onto its
 * contents, open the second drawer from there, inspect. Heights in metres from the floor. */
struct DrawerQuestion {
  double lowest_bottom_m = 0, lowest_height_m = 0.16, lowest_contents_m = 0.16;
  double second_bottom_m = 0.20, second_height_m = 0.14;
  int modules = 3, wedges = 0, blocks = 0, assembled_wedges = 0;
};
/** Feasible when the lowest drawer's front is in the arm's band (2-18 cm above the floor), it is
 * full (contents within 2 cm of its top, so that they, not its walls, are the ledge), the ledge
 * of its contents is climbed (AnswerLedge: from the drawer's side, over walls no higher than the
 * contents; or from its open end onto the front panel's top, 0-2 cm above the contents, and down
 * the 2 cm deep panel onto them), and the second drawer's front is in the arm's band from the top
 * of those contents. */
WorldAnswer AnswerDrawer(const DrawerQuestion& q);

/** Where the drawer family's label is stuck: its centre's height and whether on a drawer's front
 * (else on the desk's face). */
struct LabelPlacement {
  double z_m = 0;
  bool on_front = false;
};
/** The label of half-height @p half_height drawn at height @p z on a desk @p desk_height high
 * whose drawers' fronts span @p fronts (bottom, top; each taller than the label) lies wholly on
 * one surface: on the front its centre is on, moved onto it; else on the desk's face, moved the
 * least to clear every front and stay under the top; else (no room there) on the nearest front. */
LabelPlacement LabelOnASurface(double z, double half_height,
                               const std::vector<std::pair<double, double>>& fronts,
                               double desk_height);

}  // namespace rampart::sim
