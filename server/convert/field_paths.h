// Field paths: reading and writing numeric Scenario fields by name, for sweep
// axes and sensitivities ("model.stiffness_n_per_m", "model.link2.length_m",
// "initial.equilibrium.phi1_deg") and short aliases (stiffness, damping,
// viscosity, dl, db, r, m0, phi1). Uses protobuf reflection; the path grammar
// is dot-separated field names of singular message/scalar fields.
//
// Also reads numeric Summary values by path for sensitivities
// ("delta_phi1_percent", "members.N2.maximum_n", "forces.N2.max").
//
// Thread safety: stateless functions.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "status/status.h"
#include "swingplate/v1/scenario.pb.h"

namespace swingplate::convert {

// Alias or path -> canonical path; InvalidArgument naming `field_name_for_errors`
// if the path does not name a numeric (double/float/int/uint) field.
Result<std::string> CanonicalScenarioPath(std::string_view path_or_alias,
                                          std::string_view field_name_for_errors);

// The field that setting `canonical_path` clears: viscosity and damping factor
// are exclusive at one level (model.* or model.linkK.*), so a sweep over beta
// works on a base given by D. "" for every other field. Two sweep axes on
// such a pair would clear each other (SweepPlan refuses them).
std::string ExclusiveScenarioField(std::string_view canonical_path);

// Sets the numeric field (creating parent messages; oneof parents are selected)
// and clears its ExclusiveScenarioField.
// Integer fields require an integral value.
Status SetScenarioNumber(v1::Scenario* scenario, std::string_view canonical_path, double value,
                         std::string_view field_name_for_errors);

// The field's current value, or, when unset, its preset default if known;
// used for relative sensitivity steps.
Result<double> GetScenarioNumber(const v1::Scenario& scenario, std::string_view canonical_path);

Result<double> GetSummaryNumber(const v1::Summary& summary, std::string_view path,
                                std::string_view field_name_for_errors);

// The alias table (alias, canonical path), for ModelInfo.
const std::vector<std::pair<std::string, std::string>>& ScenarioAliases();

}  // namespace swingplate::convert
