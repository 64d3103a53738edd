#include "summary_table.h"

#include <cstdio>
#include <string>

#include "summary_columns.h"

namespace swingplate::cli {
namespace {

// printf into a string of the needed length: a long message or label is
// printed whole, never cut at a buffer's size.
template <typename... Args>
std::string Format(const char* format, Args... args) {
  const int size = std::snprintf(nullptr, 0, format, args...);
  if (size <= 0) return {};
  std::string line(static_cast<size_t>(size) + 1, '\0');
  std::snprintf(line.data(), line.size(), format, args...);
  line.pop_back();
  return line;
}

}  // namespace

void PrintSummaryTable(std::ostream& out, const v1::Summary& s) {
  if (!s.label().empty()) out << Format("%-22s %s\n", "label", s.label().c_str());
  out << Format("%-22s %s\n", "status", RunStatusName(s.status()).c_str());
  if (!s.message().empty()) out << Format("%-22s %s\n", "message", s.message().c_str());
  if (s.status() != v1::RUN_STATUS_OK && s.failure_time_s() > 0) {
    out << Format("%-22s %.6g s\n", "failure at", s.failure_time_s());
  }
  const auto& i = s.initial();
  out << Format("%-22s phi1 = %.4f deg, L1 = %.9f m, phi7 = %.6f deg\n", "initial state",
                i.phi1_deg(), i.l1_m(), i.phi7_deg());
  out << Format("%-22s L1 = %.9f m, phi7 = %.6f deg, F = %.3f N (residual %.2g, %u iterations)\n",
                "static equilibrium", i.l1_equilibrium_m(), i.phi7_equilibrium_deg(),
                i.holding_force_n(), i.equilibrium_residual(), i.iterations());
  out << Format("%-22s %s\n", "semicycle complete", s.semicycle_complete() ? "yes" : "no");
  out << Format("%-22s %.6f s (last step with phi1_dot > 0: %.3f s)\n", "tau", s.tau_s(),
                s.tau_last_step_s());
  out << Format("%-22s %.4f deg (last step %.4f deg)\n", "phi1(tau)", s.phi1_tau_deg(),
                s.phi1_last_step_deg());
  out << Format("%-22s %.4f %%\n", "Delta phi1", s.delta_phi1_percent());
  out << Format("%-22s %.5f rad/s\n", "max |phi1_dot|", s.max_phi1_dot_rad_s());
  for (int k = 0; k < s.semicycle_end_times_s_size(); ++k) {
    const double phi = k < s.semicycle_end_phi1_deg_size() ? s.semicycle_end_phi1_deg(k) : 0.0;
    out << Format("%-22s t = %.6f s, phi1 = %.4f deg\n",
                  ("semicycle " + std::to_string(k + 1) + " end").c_str(),
                  s.semicycle_end_times_s(k), phi);
  }
  if (s.members_size() > 0) {
    out << "\nmember forces (N)\n";
    out << Format("  %-4s %-8s %12s %12s %12s %12s %12s %12s %9s\n", "", "rise", "osc. end",
                  "at phi1", "start value", "maximum", "at phi1", "end value", "extrema");
    for (const auto& m : s.members()) {
      out << Format("  %-4s %-8s %12.4f %12.4f %12.2f %12.2f %12.4f %12.2f %9u\n",
                    m.channel().c_str(), m.has_smooth_rise() ? "smooth" : "oscill.",
                    m.oscillation_end_time_s(), m.oscillation_end_phi1_deg(),
                    m.oscillation_end_value_n(), m.maximum_n(), m.maximum_phi1_deg(),
                    m.end_value_n(), m.local_extrema());
      if (!m.has_smooth_rise()) {
        out << Format(
            "  %-4s largest mean %.2f (amplitude %.2f), at the end mean %.2f (amplitude %.2f)\n",
            "", m.max_mean_n(), m.amplitude_at_max_mean_n(), m.end_mean_n(), m.end_amplitude_n());
      }
    }
  }
  if (s.forces_size() > 0) {
    out << "\nhinge forces over (0, tau]\n";
    out << Format("  %-4s %14s %10s %14s %10s %14s\n", "", "min", "at t [s]", "max", "at t [s]",
                  "end");
    for (const auto& f : s.forces()) {
      out << Format("  %-4s %14.3f %10.4f %14.3f %10.4f %14.3f\n", f.channel().c_str(), f.min(),
                    f.time_of_min_s(), f.max(), f.time_of_max_s(), f.end());
    }
  }
  const auto& st = s.stats();
  out << "\nsolver\n";
  out << Format(
      "  %llu steps (%llu rejected, %llu over friction switches), %llu friction solves, "
      "%.2f iterations per solve (max %u)\n",
      static_cast<unsigned long long>(st.steps()),
      static_cast<unsigned long long>(st.rejected_steps()),
      static_cast<unsigned long long>(st.switch_steps()),
      static_cast<unsigned long long>(st.evaluations()),
      st.evaluations() ? static_cast<double>(st.friction_iterations()) / st.evaluations() : 0.0,
      st.max_friction_iterations());
  out << Format("  final time %.6f s, energy balance error %.3g J, %.3f ms on the server\n",
                st.final_time_s(), st.energy_balance_error_j(), 1e3 * st.wall_seconds());
}

}  // namespace swingplate::cli
