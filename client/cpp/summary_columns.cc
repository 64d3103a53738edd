#include "summary_columns.h"

#include "number_format.h"

namespace swingplate::cli {

std::string RunStatusName(v1::RunStatus status) {
  std::string name = v1::RunStatus_Name(status);
  const std::string prefix = "RUN_STATUS_";
  if (name.rfind(prefix, 0) == 0) name.erase(0, prefix.size());
  return name.empty() ? std::to_string(static_cast<int>(status)) : name;
}

const v1::MemberForceAnalysis* FindMember(const v1::Summary& summary, const std::string& channel) {
  for (const auto& member : summary.members()) {
    if (member.channel() == channel) return &member;
  }
  return nullptr;
}

const v1::ForceStatistics* FindForce(const v1::Summary& summary, const std::string& channel) {
  for (const auto& force : summary.forces()) {
    if (force.channel() == channel) return &force;
  }
  return nullptr;
}

const std::vector<SummaryColumn>& SummaryColumns() {
  using S = v1::Summary;
  static const std::vector<SummaryColumn> columns = [] {
    std::vector<SummaryColumn> c = {
        {"status", [](const S& s) { return RunStatusName(s.status()); }},
        {"tau_s", [](const S& s) { return FormatDouble(s.tau_s()); }, "s"},
        {"tau_last_step_s", [](const S& s) { return FormatDouble(s.tau_last_step_s()); }, "s"},
        {"phi1_tau_deg", [](const S& s) { return FormatDouble(s.phi1_tau_deg()); }, "deg"},
        {"delta_phi1_percent", [](const S& s) { return FormatDouble(s.delta_phi1_percent()); },
         "%"},
        {"max_phi1_dot_rad_s", [](const S& s) { return FormatDouble(s.max_phi1_dot_rad_s()); },
         "rad/s"},
    };
    for (const char* member : {"N2", "N4", "N6"}) {
      c.push_back({std::string("members.") + member + ".maximum_n",
                   [member](const S& s) {
                     const auto* m = FindMember(s, member);
                     return m ? FormatDouble(m->maximum_n()) : std::string();
                   },
                   "N"});
    }
    for (const char* force : {"N2"}) {
      c.push_back({std::string("forces.") + force + ".min",
                   [force](const S& s) {
                     const auto* f = FindForce(s, force);
                     return f ? FormatDouble(f->min()) : std::string();
                   },
                   "N"});
    }
    c.push_back({"initial.holding_force_n",
                 [](const S& s) { return FormatDouble(s.initial().holding_force_n()); }, "N"});
    c.push_back({"stats.steps", [](const S& s) { return std::to_string(s.stats().steps()); }});
    c.push_back({"stats.energy_balance_error_j",
                 [](const S& s) { return FormatDouble(s.stats().energy_balance_error_j()); }, "J"});
    c.push_back({"message", [](const S& s) { return s.message(); }});
    c.push_back({"label", [](const S& s) { return s.label(); }});
    return c;
  }();
  return columns;
}

}  // namespace swingplate::cli
