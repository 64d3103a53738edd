#include "paper/reproduction_report.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace swingplate::paper {
namespace {

std::string Number(double v, int digits = 6) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A difference printed to 3 significant digits, exactly 0 when it is round-off.
std::string Difference(double computed, double paper) {
  const double d = computed - paper;
  return Number(std::abs(d) <= 1e-12 * std::max(1.0, std::abs(paper)) ? 0.0 : d, 3);
}

std::string Verdict(const FigureRow& r, int p) {
  if (r.tolerance <= 0.0) return "info";
  return r.Within(p) ? "ok" : "DIFFERS";
}

void CurvesJson(std::ostringstream& o, const std::vector<Figure4Curve>& curves) {
  o << "[";
  for (size_t k = 0; k < curves.size(); ++k) {
    const Figure4Curve& c = curves[k];
    o << (k ? ",\n    " : "\n    ") << "{\"label\": " << Quote(c.label)
      << ", \"delta_l_m\": " << Number(c.delta_l) << ", \"delta_b_m\": " << Number(c.delta_b)
      << ", \"friction_radius_m\": " << Number(c.friction_radius)
      << ", \"friction_torque_nm\": " << Number(c.friction_torque) << ", \"stiffness_n_per_m\": [";
    for (size_t i = 0; i < c.stiffness.size(); ++i) o << (i ? ", " : "") << Number(c.stiffness[i]);
    o << "]";
    for (int p = 0; p < kPresets; ++p) {
      o << ", \"" << PresetName(p) << "\": {\"delta_phi1_percent\": [";
      for (size_t i = 0; i < c.delta_phi1[p].size(); ++i)
        o << (i ? ", " : "") << Number(c.delta_phi1[p][i], 8);
      o << "], \"status\": [";
      for (size_t i = 0; i < c.status[p].size(); ++i) o << (i ? ", " : "") << Quote(c.status[p][i]);
      o << "]}";
    }
    o << "}";
  }
  o << "\n  ]";
}

}  // namespace

std::string ToJson(const Reproduction& r) {
  std::ostringstream o;
  o << "{\n  \"scenarios\": " << r.scenarios << ",\n  \"wall_seconds\": " << Number(r.wall_seconds)
    << ",\n  \"rows\": [";
  for (size_t i = 0; i < r.rows.size(); ++i) {
    const FigureRow& row = r.rows[i];
    o << (i ? ",\n    " : "\n    ") << "{\"item\": " << Quote(row.item)
      << ", \"quantity\": " << Quote(row.quantity) << ", \"condition\": " << Quote(row.condition)
      << ", \"unit\": " << Quote(row.unit) << ", \"paper\": " << Number(row.paper, 9)
      << ", \"tolerance\": " << Number(row.tolerance);
    for (int p = 0; p < kPresets; ++p) {
      o << ", \"" << PresetName(p) << "\": {\"computed\": " << Number(row.computed[p], 9)
        << ", \"difference\": " << Difference(row.computed[p], row.paper)
        << ", \"verdict\": " << Quote(Verdict(row, p)) << "}";
    }
    o << ", \"note\": " << Quote(row.note) << "}";
  }
  o << "\n  ],\n  \"figure4\": ";
  CurvesJson(o, r.figure4);
  o << ",\n  \"figure4_r050\": ";
  CurvesJson(o, r.figure4_r050);
  o << ",\n  \"figure4_m0_100\": ";
  CurvesJson(o, r.figure4_m0_100);
  o << "\n}\n";
  return o.str();
}

std::string ToMarkdown(const Reproduction& r) {
  std::ostringstream o;
  o << "| item | quantity | condition | paper | reproduction preset | diff | as printed | diff | "
       "agreement |\n"
       "|---|---|---|---:|---:|---:|---:|---:|---|\n";
  for (const FigureRow& row : r.rows) {
    const std::string unit = row.unit.empty() ? "" : " " + row.unit;
    o << "| " << row.item << " | " << row.quantity << " | " << row.condition << " | "
      << Number(row.paper, 7) << unit;
    for (int p = 0; p < kPresets; ++p)
      o << " | " << Number(row.computed[p], 7) << " | " << Difference(row.computed[p], row.paper);
    o << " | ";
    if (row.tolerance > 0) {
      o << "±" << Number(row.tolerance, 3) << ": " << Verdict(row, 0) << " / " << Verdict(row, 1);
    } else {
      o << "not a check";
    }
    if (!row.note.empty()) o << " (" << row.note << ")";
    o << " |\n";
  }
  return o.str();
}

std::string Figure4Csv(const Reproduction& r) {
  std::ostringstream o;
  o << "figure,curve,preset,stiffness_n_per_m,delta_phi1_percent,status\n";
  const std::pair<const char*, const std::vector<Figure4Curve>*> families[3] = {
      {"figure4", &r.figure4},
      {"figure4_r050", &r.figure4_r050},
      {"figure4_m0_100", &r.figure4_m0_100}};
  for (const auto& [name, curves] : families) {
    for (size_t k = 0; k < curves->size(); ++k) {
      const Figure4Curve& c = (*curves)[k];
      for (int p = 0; p < kPresets; ++p) {
        for (size_t i = 0; i < c.stiffness.size(); ++i) {
          o << name << "," << k + 1 << "," << PresetName(p) << "," << Number(c.stiffness[i], 10)
            << "," << Number(c.delta_phi1[p][i], 10) << "," << c.status[p][i] << "\n";
        }
      }
    }
  }
  return o.str();
}

std::string ToText(const Reproduction& r, const std::string& suffix) {
  std::ostringstream o;
  char line[512];
  std::snprintf(line, sizeof line, "%-4s %-46s %-44s %12s %12s %10s %12s %10s  %s\n", "item",
                "quantity", "condition", "paper", "reproduction", "diff", "as printed", "diff",
                "agreement");
  o << line;
  for (const FigureRow& row : r.rows) {
    // Texts wider than their column widen the row instead of being cut.
    o << std::left << std::setw(4) << row.item << ' ' << std::setw(46) << row.quantity << ' '
      << std::setw(44) << row.condition << std::right;
    std::snprintf(line, sizeof line, " %12.7g %12.7g %10.3g %12.7g %10.3g  ", row.paper,
                  row.computed[0], row.computed[0] - row.paper, row.computed[1],
                  row.computed[1] - row.paper);
    o << line << (row.tolerance > 0 ? Verdict(row, 0) + " / " + Verdict(row, 1) : "info") << "\n";
  }
  std::snprintf(line, sizeof line, "%ld scenarios in %.2f s%s\n", r.scenarios, r.wall_seconds,
                suffix.c_str());
  o << line;
  return o.str();
}

}  // namespace swingplate::paper
