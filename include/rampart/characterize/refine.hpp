/** @file
 * Sub-cell pose refinement of characterized features (docs/characterization.md, "Refinement").
 *
 * The search places a template on a grid of map cells and of orientations (10° by default), and
 * accepts it wherever every cell centre falls on the right side of the step the template
 * describes: a ledge is accepted at every anchor whose floor and top column centres straddle its
 * edge, a band one template cell wide (50 mm for the shipped ledges). A ramp or a bridge must go
 * within about 1 cm and 2° of the true edge, so each feature is given a continuous pose.
 *
 * Why an edge fit and not a direct maximisation of log P: the shipped likelihood functions are
 * steps (logistic widths of 3 mm), so log P over (x, y, yaw) is flat wherever every sample lies on
 * its side of the edge and falls off a cliff elsewhere; a local optimiser of log P (pattern search,
 * Nelder–Mead, even with sub-samples per cell) stops anywhere on that plateau, and for a gap wider
 * or narrower than the template's nominal width the plateau stays a centimetre or more wide however
 * finely the cells are sub-sampled. The information that does fix the pose is where the map's
 * height crosses from one of the template's functions to the next, so the refinement fits the step
 * edges the template itself describes:
 *
 *  1. Template edges: in each row, every pair of consecutive columns i < i' whose functions are
 *     not constant ("don't care" columns between them are skipped) and whose symbols differ, at
 *     body x_b half-way between them, with the two functions A (column i) and B (column i'). A
 *     ledge has one (floor | top, or floor | don't care | top), a gap two (support | gap |
 *     support). Only boundaries across body x are used; a template without one cannot be refined
 *     (kNoEdge).
 *  2. Scan lines: for each such row, lines along body x every map cell across the row, sampled
 *     every half map cell over x_b ± (i' - i + 1) / 2 template cells; where the boundary reaches
 *     the template's first or last row, also one template cell beyond it, continuing that row
 *     (the edge's quantisation on the map grid averages out over a longer baseline: over the
 *     15 cm of the shipped ledges alone the 95th percentile of the yaw error is about 2°, over
 *     25 cm about 1°). Lines that find no step drop out; at least half of the lines inside the
 *     template must find it. A sample is unknown where the map cell under it is unknown (as the
 *     search reads unknown); else it is the bilinear interpolation of the known cells around it
 *     (ElevationMap::HeightBilinear). Heights are relative to the median of the known samples
 *     over the reference cell.
 *  3. Edge point of a line: D(u) = log l_A(h) - log l_B(h) (unknown: log of the unknown
 *     likelihoods) changes sign from + to - at the step; the sign change nearest x_b is taken.
 *     When both sides are known, the point is where h crosses the mid-level between the median
 *     heights of the two sides (the 50 % point of the step, unbiased for any step height; the
 *     D = 0 point would be biased towards the side whose band is narrower); when one side is
 *     unknown, the point half-way between the last known and the first unknown sample.
 *  4. Fit: one direction for all edges of the template (total least squares on the points, each
 *     edge centred on its own mean), so a gap's two sides give one yaw; points farther than
 *     max(1.5 map cells, 3 robust sigmas) from their line are dropped once and the fit repeated.
 *     The template body x becomes the fitted normal; the centre is placed so that the template's
 *     edges lie on the fitted ones in the least-squares sense (on a gap: centred between the two
 *     sides, whatever its width), and keeps the discrete centre's position along the edge.
 *  5. Steps 2–4 are repeated from the fitted pose (at most 4 times, until it moves by less than
 *     0.1 mm and 0.01°), so that the scan lines end up perpendicular to the edge.
 *
 * Bounds and acceptance: the fitted pose is kept only when its centre lies within one search step
 * (SearchOptions::position_stride map cells) of the discrete centre and its yaw within one
 * orientation step (2π / SearchOptions::orientations) of the discrete one, and when, evaluated
 * with the search's own sampling (each template cell reads the map cell under its centre), it
 * still passes P > α^M and its two ends still lie in the feature's two regions. Otherwise the
 * feature keeps its discrete pose and its status says why. The bounds keep the refinement local
 * (it never jumps to another edge), so a feature accepted half a template cell or two
 * orientations from the edge is not refined (kOutOfBounds); but the search accepts an edge at
 * every anchor and orientation the template tolerates, so a group usually has members close to
 * the edge: RefineFeatures gives each group a refined representative by refining its best member
 * and, when that one's fit lies beyond the bounds, the member nearest the fitted pose next.
 *
 * Error model: on a map whose cells take the height under their centre (the synthetic scenes) an
 * edge is known to half a map cell per line; the fit averages over all lines of all rows. Height
 * noise of σ moves a line's 50 % point by about σ / step × one map cell. Measured accuracy:
 * docs/characterization.md.
 */
#pragma once

#include <span>

#include "rampart/characterize/search.hpp"

namespace rampart::characterize {

/**
 * The refined pose of @p feature, found by @p tmpl in @p map (the algorithm above). Does not
 * modify @p feature. Deterministic: depends only on the map, the regions, the template, the
 * feature's discrete pose and regions, and options.alpha / orientations / position_stride.
 * @pre @p feature was found in @p map with @p tmpl by Characterize or CharacterizeReference with
 * @p options; @p regions was segmented from @p map.
 * @return status kOk with the refined pose, or another status with the discrete pose.
 */
RefinedPose RefineFeature(const map::ElevationMap& map, const terrain::RegionMap& regions,
                          const Template& tmpl, const Feature& feature,
                          const SearchOptions& options = {});

/**
 * Refines the features of @p result as options.refine says, over options.threads threads:
 *  - kOff: nothing;
 *  - kGroups: for each group, its best member; if that one is not refined and its fit found the
 *    edge, the untried member nearest the fitted pose (distance in search steps plus orientation
 *    steps), else the next best; at most 6 members. The first refined one becomes
 *    FeatureGroup::refined_member; the members not tried keep status kNotRun;
 *  - kAll: every feature (RefineFeature), then each group's refined_member as for kGroups.
 * Stores Feature::refined, sets result.stats.refined and refine_seconds; the discrete fields are
 * not touched.
 * @pre @p result came from a search of @p map with @p templates and @p options.
 */
void RefineFeatures(const map::ElevationMap& map, const terrain::RegionMap& regions,
                    std::span<const Template> templates, const SearchOptions& options,
                    Characterization& result);

}  // namespace rampart::characterize
