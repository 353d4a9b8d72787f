// Verdicts against the world in `rampart run` and the batch tables (docs/generated-worlds.md):
// completed and confirmed, cannot and confirmed, false "cannot", false "completed".
#pragma once

#include <string>
#include <vector>

#include "run_mission.hpp"

namespace rampart::cli {

/** "false cannot" for false_cannot and so on: the table's row names. */
std::string JudgementLabel(const std::string& judgement);

/** Prints, after `rampart run`'s verdict, the verdict against the scenario's stated answer
 * (when it states one, or when a "completed" was contradicted). */
void PrintJudgement(const RunOutput& out);

/** Fills t.judgements from the runs' judgements, when some run's scenario states its answer
 * (@p expected) or some run is a false "completed". */
void CountJudgements(BatchTable& t, const std::vector<std::string>& judgements,
                     const std::vector<char>& expected);

/** The table's "against the world" rows (empty when t.judgements is). */
std::string FormatJudgements(const BatchTable& t);

}  // namespace rampart::cli
