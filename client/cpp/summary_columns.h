// Summary columns: the Summary values a sweep or job result row shows, named
// by their summary paths ("delta_phi1_percent", "members.N2.maximum_n",
// "forces.N2.max"), the same names the server uses for sensitivities. One
// table serves the CSV writer and the human tables.
//
// Thread safety: immutable after first use; safe from any thread.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "swingplate/v1/scenario.pb.h"

namespace swingplate::cli {

struct SummaryColumn {
  std::string name;
  std::function<std::string(const v1::Summary&)> text;
  std::string unit = {};  // as in the proto's comments; "" for text and counts
};

const std::vector<SummaryColumn>& SummaryColumns();

// "OK", "FRICTION_LOCKING", ... (the enum name without its prefix).
std::string RunStatusName(v1::RunStatus status);

// The member analysis / force statistics of a channel, or nullptr.
const v1::MemberForceAnalysis* FindMember(const v1::Summary& summary, const std::string& channel);
const v1::ForceStatistics* FindForce(const v1::Summary& summary, const std::string& channel);

}  // namespace swingplate::cli
