// `rampart batch` in a build without MPI: one process, its threads (docs/batch.md).
#include "batch.hpp"
#include "rampart/common/error.hpp"

namespace rampart::cli {

bool BuiltWithMpi() { return false; }

std::optional<std::vector<BatchRun>> RunPlanOverMpi(const BatchPlan&, int* exit_status,
                                                    int* ranks) {
  *exit_status = 2;
  *ranks = 1;
  RAMPART_THROW(SourceLocation{"rampart batch"}, "this build of rampart has no MPI");
}

}  // namespace rampart::cli
