// summary.json of an impact run, made from its RunResult (never read back): the keys are documented in
// README.md ("Outputs") and docs/.
#pragma once

#include <nlohmann/json.hpp>

#include "scenarios/result.h"

namespace ped::scenarios {

/// Sets every result key of summary.json in `summary` (status, reason and the run directory's own keys are the
/// RunDirectory's).
void put_summary(const RunResult& r, nlohmann::json& summary);

/// The scalar keys of a summary (numbers, strings, booleans, null; nested objects flattened with '.'), for
/// `pedimpact compare`.
nlohmann::json summary_scalars(const nlohmann::json& summary);

}  // namespace ped::scenarios
