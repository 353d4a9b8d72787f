/** @file
 * The exhaustive template search of environment characterization (paper §III-A).
 *
 * For every candidate position on a grid over the map and every orientation on a grid of angles,
 * the map is sampled under the rotated template, P = ∏ l_i(h_i) is evaluated in log space (paper
 * eq. 2), the pose is accepted when P > α^M, and kept only when the template's two ends lie in two
 * different traversable regions ("candidate poses are only valid if the ends of the feature connect
 * two traversable regions").
 *
 * Sampling semantics, identical in both implementations below:
 *  - candidate positions are the centres of the map cells (ix, iy) with ix and iy multiples of
 *    SearchOptions::position_stride; orientation o of N is yaw_o = 2π o / N (the template's body x
 * axis);
 *  - template cell k reads the map cell anchor + offset_k, offset_k = floor(0.5 + R(yaw_o) c_k /
 * res) where c_k is the cell's body-frame centre (map::RotatedGridSampler); cells outside the map
 * read unknown;
 *  - h_i = height(cell i) - height(reference cell), in double; an unknown reference rejects the
 * pose; an unknown cell contributes log of its function's unknown likelihood;
 *  - log P = Σ_k log l_k(h_k) summed in storage order k = 0 … M-1 with Likelihood::Log; accepted
 * iff log P > M log α;
 *  - the ends read the region ids of the map cells under the first and second end cells; the pose
 * is valid iff both are regions and they differ.
 *
 * Both implementations return the same features, bit for bit, in the same canonical order
 * (template, anchor iy, anchor ix, orientation).
 */
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rampart/characterize/template.hpp"
#include "rampart/common/geometry.hpp"
#include "rampart/map/elevation_map.hpp"
#include "rampart/terrain/regions.hpp"

namespace rampart::characterize {

/** Which features the search refines to a sub-cell pose (refine.hpp, RefineFeatures). */
enum class RefineMode {
  kOff,     ///< none: every Feature::refined has status kNotRun
  kGroups,  ///< for each group, members until one is refined (FeatureGroup::refined_member)
  kAll,     ///< every feature, and each group's refined_member as for kGroups
};

struct SearchOptions {
  /** Minimum average per-cell likelihood: accept when P > alpha^M (paper: 0.95). In (0, 1). */
  double alpha = 0.95;
  /** Orientations on [0, 2π): 36 is every 10°. >= 1. */
  int orientations = 36;
  /** Candidate positions every this many map cells along x and y. >= 1. */
  int position_stride = 1;
  /** Worker threads of the fast search (the reference is single-threaded). >= 1. */
  int threads = 2;
  /** After the search, refine poses to sub-cell accuracy (refine.hpp, RefineFeatures). Changes
   * no field of the discrete search, only Feature::refined and FeatureGroup::refined_member. */
  RefineMode refine = RefineMode::kGroups;

  /** @throws InputError naming the option for a value out of range. */
  void Validate() const;
};

/** Outcome of the sub-cell refinement of one feature (refine.hpp). */
enum class RefineStatus {
  kNotRun,          ///< not tried: refinement off, or (kGroups) a member not needed
  kOk,              ///< RefinedPose holds the refined pose
  kNoEdge,          ///< too few of the template's step edges were found in the map
  kOutOfBounds,     ///< the fitted pose lies farther than the bounds from the discrete one
  kRejected,        ///< the fitted pose no longer passes P > α^M
  kRegionsChanged,  ///< the fitted pose's ends no longer lie in the feature's two regions
};

/** "ok", "not-run", "no-edge", "out-of-bounds", "rejected", "regions-changed". */
const char* ToString(RefineStatus status);

/** A feature's continuous pose (refine.hpp). When !ok(), pose and template_yaw_rad are the
 * discrete ones and log_likelihood is the discrete log P. */
struct RefinedPose {
  RefineStatus status = RefineStatus::kNotRun;
  /** As Feature::pose: the template centre, yaw from the first end to the second. */
  Pose2 pose;
  double template_yaw_rad = 0;  ///< the template body x axis, radians in [-π, π)
  /** log P at the refined pose, each template cell reading the map cell under its centre. */
  double log_likelihood = 0;
  int edge_points = 0;    ///< step-edge points the fit kept (all edges of the template)
  double edge_rms_m = 0;  ///< RMS distance of those points to the fitted edge line(s), metres

  bool ok() const { return status == RefineStatus::kOk; }
};

/** One accepted, valid feature pose. */
struct Feature {
  int template_index = 0;  ///< into the template list searched
  std::string template_name;
  /** x, y: world position of the template's centre (its anchor cell's centre), metres; yaw:
   * direction from the first end to the second (ledge: bottom towards top; gap: across), radians in
   * [-π, π). */
  Pose2 pose;
  int orientation = 0;          ///< index o of the orientation grid
  double template_yaw_rad = 0;  ///< yaw_o, the template body x axis
  map::Index anchor{0, 0};      ///< map cell under the template centre
  double log_likelihood = 0;    ///< log P
  double score = 0;             ///< P^(1/M), the geometric mean of the cell likelihoods
  std::int32_t first_region = terrain::kNoRegion;
  std::int32_t second_region = terrain::kNoRegion;
  Position2 first_end_m{0, 0};   ///< centre of the map cell under the first end
  Position2 second_end_m{0, 0};  ///< centre of the map cell under the second end
  /** The sub-cell pose (RefineFeature); status kNotRun when SearchOptions::refine is kOff, or is
   * kGroups and this member was not needed for its group's representative. */
  RefinedPose refined;
};

/** Equivalent features: same template, same (ordered) region pair; any one serves. */
struct FeatureGroup {
  int template_index = 0;
  std::string template_name;
  std::int32_t first_region = terrain::kNoRegion;
  std::int32_t second_region = terrain::kNoRegion;
  std::vector<std::size_t> members;  ///< indices into Characterization::features, best score first
  double best_score = 0;
  /** The group's refined representative: the member whose refined pose (Feature::refined) the
   * refinement chose for the group (RefineFeatures), none if refinement is off or no member could
   * be refined. Not necessarily members.front(): that one may lie farther than the bounds. */
  std::optional<std::size_t> refined_member;
};

struct SearchStats {
  std::uint64_t poses_total = 0;  ///< positions × orientations × templates
  /** Poses whose likelihood was (at least partly) evaluated: every pose for the reference; for the
   * fast search, those whose ends lie in two different regions. */
  std::uint64_t poses_evaluated = 0;
  std::uint64_t cells_evaluated = 0;  ///< cell likelihoods (or bounds) computed
  std::uint64_t map_cells = 0;
  int templates = 0;
  int orientations = 0;
  int threads = 1;
  double seconds = 0;         ///< the whole call, refinement included
  std::uint64_t refined = 0;  ///< features whose refinement succeeded (RefineStatus::kOk)
  double refine_seconds = 0;  ///< of which spent refining
};

struct Characterization {
  std::vector<Feature> features;  ///< canonical order: template, anchor iy, anchor ix, orientation
  std::vector<FeatureGroup> groups;  ///< best score first
  SearchStats stats;
};

/**
 * The fast search (docs/characterization.md, "The search"): per-(template, orientation) precomputed
 * cell offsets; candidate anchors restricted up front to those whose two ends fall in two different
 * regions (run-length intersection of region rows); a vectorised float pre-filter on the two most
 * selective cells over each anchor interval; then the cells in a greedy most-selective-first order
 * with a cheap upper bound on each log-likelihood, stopping as soon as the running bound falls
 * below log α^M; survivors scored exactly in storage order with Likelihood::Log; work items spread
 * over options.threads threads. Returns the same features as CharacterizeReference, bit for bit.
 * Then, unless options.refine is kOff, features are refined (RefineFeatures); refinement depends
 * only on the features, so both functions also return the same refined poses.
 *
 * A map with no traversable region logs a warning and returns no feature.
 * @pre @p regions was segmented from @p map (same size).
 * @throws InputError for invalid options.
 */
Characterization Characterize(const map::ElevationMap& map, const terrain::RegionMap& regions,
                              std::span<const Template> templates,
                              const SearchOptions& options = {});

/** The paper's loop written plainly: every position, every orientation, every cell, then the ends.
 */
Characterization CharacterizeReference(const map::ElevationMap& map,
                                       const terrain::RegionMap& regions,
                                       std::span<const Template> templates,
                                       const SearchOptions& options = {});

/** World centres of the template cells of @p feature (k order), for pictures. */
std::vector<Position2> FeatureCellCenters(const Template& tmpl, const Feature& feature);

}  // namespace rampart::characterize
