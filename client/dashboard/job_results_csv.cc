#include "job_results_csv.h"

#include "simulate_events.h"

namespace swingplate::dashboard {
namespace {

// RFC 4180: quote a cell that holds a comma, quote or line break.
std::string CsvCell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string Number(double value) {
  std::string out;
  AppendJsonNumber(&out, value);
  return out == "null" ? "" : out;
}

}  // namespace

std::string CsvHeader(const std::vector<std::string>& fields) {
  std::string line = "index";
  for (const std::string& f : fields) line += "," + CsvCell(f);
  line +=
      ",status,tau_s,tau_last_step_s,phi1_tau_deg,phi1_last_step_deg,delta_phi1_percent,"
      "max_phi1_dot_rad_s,message\n";
  return line;
}

std::string CsvRow(const swingplate::v1::PointResult& result,
                   const std::vector<std::string>& fields) {
  std::string line = std::to_string(result.index());
  for (const std::string& f : fields) {
    line += ',';
    for (const auto& p : result.parameters()) {
      if (p.field() == f) {
        line += Number(p.value());
        break;
      }
    }
  }
  const auto& s = result.summary();
  line += ',' + swingplate::v1::RunStatus_Name(s.status());
  for (double v : {s.tau_s(), s.tau_last_step_s(), s.phi1_tau_deg(), s.phi1_last_step_deg(),
                   s.delta_phi1_percent(), s.max_phi1_dot_rad_s()}) {
    line += ',' + Number(v);
  }
  line += ',' + CsvCell(s.message()) + '\n';
  return line;
}

}  // namespace swingplate::dashboard
