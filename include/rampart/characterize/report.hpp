/** @file
 * A characterization as JSON (`rampart characterize --json`):
 * @code
 *   {"features": [{"template": "ledge-160", "kind": "ledge", "structure": "ramp-160",
 *                  "x": 1.20, "y": 0.45, "yaw": 1.571, "score": 0.97, "regions": [2, 5],
 *                  "ends_m": [[x1, y1], [x2, y2]], "orientation": 9, "log_likelihood": -0.7}],
 *    "groups":   [{"template": "ledge-160", "regions": [2, 5], "best_score": 0.97, "features": [0,
 * 3]}], "regions":  [{"id": 2, "area_m2": 3.1, "height_m": 0.00, …}], "links":    [{"regions": [2,
 * 5], "distance_m": 0.2, "step_m": 0.16}], "templates": [{"name": "ledge-160", "kind": "ledge",
 * "structure": "ramp-160", "cells": 40, "cell_size_m": 0.05, "source": "…"}], "stats":
 * {"poses_total": …, "poses_evaluated": …, "cells_evaluated": …, "seconds": …, …}}
 * @endcode
 * `yaw` points from the feature's first end to its second; `regions` lists them in the same order;
 * `groups[].features` are indices into `features`, best first. Each feature also has the sub-cell
 * pose of refine.hpp:
 * @code
 *   "refined": {"status": "ok", "ok": true, "x": 1.2034, "y": 0.4512, "yaw": 1.5533,
 *               "template_yaw": 1.5533, "log_likelihood": -0.41, "edge_points": 30,
 *               "edge_rms_m": 0.002}
 * @endcode
 * where, unless `ok`, x, y, yaw, template_yaw and log_likelihood repeat the discrete pose and
 * `status` says why (RefineStatus: not-run, no-edge, out-of-bounds, rejected, regions-changed);
 * `groups[].refined_feature` is the index of the group's refined representative
 * (FeatureGroup::refined_member), null if none; `stats` adds `refined` (features refined) and
 * `refine_seconds` (included in `seconds`).
 */
#pragma once

#include <nlohmann/json.hpp>
#include <span>

#include "rampart/characterize/search.hpp"

namespace rampart::characterize {

nlohmann::json CharacterizationToJson(const Characterization& result,
                                      const terrain::RegionMap& regions,
                                      std::span<const Template> templates);

}  // namespace rampart::characterize
