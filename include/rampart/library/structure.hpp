/** @file
 * The structure library (paper §III-C): S = {s_1, …, s_N}, s_n = {F_n, A_n} — a feature template
 * F_n (rampart/characterize/template.hpp) that says what kind of environment the structure
 * augments, and an assembly plan A_n, itself a controller of construction actions (pickUpBlock,
 * placeWedge, …) that the planner resolves against the robot design library like any other action.
 * Each structure also has its geometry (the pieces and their poses), its bill of materials and its
 * placement relative to the pose of the feature characterization found.
 *
 * Beyond the paper, whose templates and plans were written by hand, DesignRamp() and DesignBridge()
 * generate all of it from a target ledge height or gap width and the materials available, and
 * refuse what the physics forbids (paper §III-B: bridges longer than 480 mm cannot carry three
 * modules at their centre; no cluster drives up an incline steeper than 45°).
 *
 * Frames (metres, radians). The structure frame: x along the direction the robot drives over the
 * structure, z up, origin at the middle of the structure's first edge on the ground (a ramp's foot,
 * a bridge's near end). A piece's position is the centre of its bottom face; a wedge's incline
 * rises along its own +x, and its magnet face is its tall face at its +x end; a block has magnets
 * on its ±x faces and interlocks on top and bottom. The feature frame is the template's body frame
 * (characterize: origin at the grid centre, +x from the first end to the second); for the shipped
 * and generated templates the origin lies on the ledge's edge or in the middle of the gap.
 *
 * The assembly order (AssemblyOrder()): a piece goes down after the pieces beneath it (lowest level
 * first) and, on one level, farthest along x first. The builder sets each piece down from the
 * structure's −x side (it faces +x, the direction driven over the structure), so it never reaches
 * over a piece it placed. A structure file lists its pieces in any order; each piece must join one
 * that goes down before it.
 *
 * Assembly plans as controllers: AssemblyPlan() returns a GR(1) specification with one input `done`
 * (the current construction action has finished), an integer output `step` (0 … steps().size(),
 * the last value meaning complete), one Boolean output per construction action used, and
 * `complete`. Its strategy performs steps()[step].action until `done`, then moves on;
 * steps()[step].piece says which piece a pick or place refers to.
 *
 * Structure files (YAML, one structure a file, in data/structures/):
 * @code
 *   name: bridge-160
 *   kind: bridge                 # ramp | bridge
 *   template: gap-160            # a template of the characterization (by name)
 *   target_m: 0.16               # ledge height or gap width it is for
 *   description: "the paper's bridge: two wedges and a block"
 *   pieces:                      # any order (assembled in AssemblyOrder())
 *     - {kind: wedge, at: [0.04, 0, 0]}               # at: bottom-face centre [x, y, z] m
 *     - {kind: block, at: [0.12, 0, 0]}
 *     - {kind: wedge, at: [0.20, 0, 0], yaw_deg: 180}
 * @endcode
 */
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rampart/characterize/template.hpp"
#include "rampart/common/geometry.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/synth/spec.hpp"

namespace rampart::library {

/**
 * The most pieces a structure file may list. Each piece is checked against every earlier one (its
 * placement) and becomes two steps of the assembly plan, a GR(1) specification synthesized before
 * the structure is built; the shipped structures have at most 6. Beyond the limit
 * the reader stops at the first piece too many: `FILE:LINE:COL: structure 'x' lists more than 100
 * pieces (limit 100, library::kMaxStructurePieces)`.
 */
inline constexpr int kMaxStructurePieces = 100;

/** The most structure files StructureLibrary::Load reads (every name is checked against the earlier
 * ones): `DIR: more than 1000 structure files (limit 1000, library::kMaxStructures)`. */
inline constexpr int kMaxStructures = 1000;

enum class PieceKind { kBlock, kWedge };
/** "block", "wedge". */
const char* PieceKindName(PieceKind kind);

/** One passive piece of a structure, in the structure frame. */
struct Piece {
  PieceKind kind = PieceKind::kBlock;
  double x_m = 0, y_m = 0, z_m = 0;  ///< centre of the bottom face
  double yaw_rad = 0;                ///< a wedge rises along its own +x
  SourceLocation where;              ///< in a structure file
};

/** What a structure is made of. */
struct BillOfMaterials {
  int blocks = 0;
  int wedges = 0;
  double mass_kg = 0;
  int pieces() const { return blocks + wedges; }
};

/** What is available to build with: counts (negative = unlimited) and the pieces' shape. */
struct Materials {
  int blocks = -1;
  int wedges = -1;
  PieceGeometry geometry;
  /** Whether @p bill fits in these materials. */
  bool Enough(const BillOfMaterials& bill) const;
};

enum class StructureKind { kRamp, kBridge };
const char* StructureKindName(StructureKind kind);

/** One construction action of an assembly plan. */
struct AssemblyStep {
  std::string action;  ///< pickUpBlock, pickUpWedge, placeBlock, placeWedge
  int piece = -1;      ///< index into Structure::pieces
};

/** Where the structure goes relative to the feature (paper; the authors' mission code drove to a
 * point 0.4 m behind the feature, placed the structure and climbed or crossed). */
struct Placement {
  Pose2 structure_in_feature;      ///< the structure frame in the feature frame
  Pose2 approach_in_feature;       ///< where the robot stands, facing +x, to place it
  std::string traverse_action;     ///< climbRamp or crossBridge: the action that uses it
  double traverse_distance_m = 0;  ///< how far to drive from the structure's origin over it
  /** The structure frame in the world, given the feature's world pose. */
  Pose2 StructureInWorld(const Pose2& feature) const { return feature * structure_in_feature; }
  Pose2 ApproachInWorld(const Pose2& feature) const { return feature * approach_in_feature; }
};

/** The least length a bridge rests on each side of the gap it spans, metres: a bridge of length L
 * spans gaps up to L - 2 kMinBridgeSupport_m (the structure library, its generator and the
 * planner's check of a measured gap all use this one figure). */
inline constexpr double kMinBridgeSupport_m = 0.02;

/** Parameters of the generators and the physical checks. Defaults: paper §III-B. */
struct DesignOptions {
  double max_bridge_length_m = 0.480;           ///< longer cannot carry three modules at its centre
  double max_incline_rad = 0.7853981633974483;  ///< 45°
  /** A bridge rests at least this far on each side of the widest gap its template accepts. */
  double min_support_m = kMinBridgeSupport_m;
  /** The ledge may stand this far above a ramp's top: the step the climbing configurations drive
   * onto unaided (Car's and Arm's max_step_m, data/library/smores-ep.yaml). */
  double max_top_rise_m = 0.015;
  /** The ledge may lie this far below a ramp's top: the drop the wheels take coming off the 45°
   * slope, over the 2 cm in which they read a slope (0.02 m · tan 45°). */
  double max_top_drop_m = 0.020;
  /** Whether a ramp whose top is @p top_m reaches a ledge @p ledge_m high, within the step the
   * cluster takes at the top (max_top_rise_m up, max_top_drop_m down). */
  bool RampTopReaches(double top_m, double ledge_m) const {
    return ledge_m - top_m <= max_top_rise_m + 1e-9 && top_m - ledge_m <= max_top_drop_m + 1e-9;
  }
  double approach_distance_m = 0.40;  ///< from the structure's near end to the approach point
};

/** A structure s = {F, A} with its geometry. Value type. */
struct Structure {
  std::string name;
  StructureKind kind = StructureKind::kRamp;
  std::string description;
  double target_m = 0;             ///< the ledge height or gap width it is designed for
  characterize::Template feature;  ///< F: the template characterization searches for
  std::vector<Piece> pieces;       ///< as listed in the file (numbered from 1 in messages)
  PieceGeometry geometry;
  Placement placement;
  std::string source;  ///< the file it was read from, or "generated"

  // geometry, derived from the pieces
  double length_m = 0;     ///< along the structure's x
  double width_m = 0;      ///< across
  double height_m = 0;     ///< top of the highest piece
  double incline_rad = 0;  ///< steepest incline driven (a wedge's)
  /** Bridges: the widest gap the template accepts, and the support on each side of it. */
  double span_m = 0;
  double support_m = 0;

  BillOfMaterials Bill() const;
  /** Indices into pieces in the order they go down: by level (z in whole block sides), lowest
   * first; on one level, largest x first; ties in the order listed. */
  std::vector<int> AssemblyOrder() const;
  /** The explicit assembly plan: for each piece in AssemblyOrder(), pick it up, place it. */
  std::vector<AssemblyStep> Steps() const;
  /** A: the assembly plan as a GR(1) specification (see the file comment); realizable. */
  synth::Specification AssemblyPlan() const;
  /** A few lines: kind, target, pieces, bill of materials, geometry, placement, template. */
  std::string Describe() const;
};

/**
 * Generates a ramp up a ledge of @p ledge_height_m: n = round(h / rise) columns of 45° wedges on
 * stacks of 0 … n−1 blocks (n wedges, n(n−1)/2 blocks), the one n whose top reaches the ledge
 * (DesignOptions::RampTopReaches), its feature template (ledge-<mm>mm: floor, then a top n·rise ±
 * half a wedge's rise above it, so that the templates of successive ramp heights cover every
 * height and a ledge no ramp reaches is still found, and answered), its assembly plan (layer by
 * layer from the ledge end, so that every piece rests on the ground or on a block and joins a
 * placed piece) and its placement (its top end against the ledge's edge).
 * @throws InputError (source "--ledge") for a height that is not positive, needs no ramp or that no
 * ramp's top reaches, a wedge
 * steeper than max_incline or of a shape the generator cannot stack, or more pieces than
 * @p materials has.
 */
Structure DesignRamp(double ledge_height_m, const Materials& materials,
                     const DesignOptions& options = {});

/**
 * Generates a bridge over a gap of @p gap_width_m: a wedge up, k blocks, a wedge down, with the
 * fewest blocks for which it rests min_support on both sides of the widest gap its template accepts
 * (the template has round(w / 40 mm) gap cells and accepts one cell more); its feature template
 * (gap-<mm>mm), assembly plan and placement (centred over the gap).
 * @throws InputError (source "--gap") for a width that is not positive, a bridge that would be
 * longer than max_bridge_length (paper §III-B), steeper wedges than max_incline, or too few pieces.
 */
Structure DesignBridge(double gap_width_m, const Materials& materials,
                       const DesignOptions& options = {});

/**
 * Checks a structure's physics and buildability: pieces do not overlap, each rests on the ground or
 * on a block placed before it, each after the first joins a placed piece (magnet faces facing, or
 * stacked), inclines are at most max_incline, a bridge is at most max_bridge_length long and rests
 * min_support on both sides of its span. @returns the problems, each naming the piece (and its file
 * line if read from a file); empty when buildable.
 */
std::vector<std::string> CheckStructure(const Structure& structure,
                                        const DesignOptions& options = {});

/** The template in the YAML format characterize::ParseTemplate reads. */
std::string TemplateToYaml(const characterize::Template& t);
/** The structure in the structure-file format (its template by name). */
std::string StructureToYaml(const Structure& s);

/** The library of structures. Value type. */
class StructureLibrary {
 public:
  StructureLibrary() = default;
  /**
   * Reads structure files (every *.yaml of a directory, by name) whose templates are found among
   * @p templates by name. @throws InputError with file and line for malformed files, unknown keys,
   * a duplicate name, an unknown template or one of another kind, a piece of unknown kind, more
   * than kMaxStructurePieces pieces or kMaxStructures files, or a structure CheckStructure()
   * rejects.
   */
  static StructureLibrary Load(const std::vector<std::filesystem::path>& paths,
                               const std::vector<characterize::Template>& templates,
                               const PieceGeometry& geometry = {});
  /** ShippedDataDir("RAMPART_STRUCTURE_DIR", "structures", the source tree's data/structures, the
   * configured prefix's share/rampart/structures) (rampart/common/data_dir.hpp). */
  static std::filesystem::path ShippedDir();
  /** Load({ShippedDir()}, characterize::LoadShippedTemplates()). */
  static StructureLibrary LoadShipped(const PieceGeometry& geometry = {});

  const std::vector<Structure>& structures() const { return structures_; }
  /** Adds a (generated) structure. @throws InputError if the name is taken. */
  void Add(Structure s);
  const Structure* Find(const std::string& name) const;
  /** The structure whose template is called @p template_name, or nullptr. */
  const Structure* ForTemplate(const std::string& template_name) const;
  /** Their feature templates, for the characterization search. */
  std::vector<characterize::Template> Templates() const;

  /**
   * Structures that can augment a feature of kind @p feature_kind (template kind: "ledge", "gap")
   * whose size (ledge height, gap width, metres) is @p size_m, and can be built from @p available:
   * ramps whose top reaches the ledge (options.RampTopReaches), bridges whose span
   * covers the gap and that rest options.min_support_m on both sides of it (size_m <=
   * min(span_m, length_m - 2 min_support_m)); fewest pieces first, then shortest. The planner
   * orders these further by its own criteria (paper §III-C: the current configuration, the distance
   * from the build point to the goal). A size <= 0 means "unknown": every structure of the kind
   * qualifies.
   */
  std::vector<const Structure*> CandidatesFor(const std::string& feature_kind, double size_m,
                                              const Materials& available,
                                              const DesignOptions& options = {}) const;

 private:
  std::vector<Structure> structures_;
};

}  // namespace rampart::library
