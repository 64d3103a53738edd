// Reproduction report: the paper-vs-computed table as JSON, Markdown, a
// terminal table and the Figure 4 CSV (for plotting). The local tool and the
// C++ client print the same layout, so their outputs compare line by line.
//
// Thread safety: pure functions.
#pragma once

#include <string>

#include "paper/reproduction_plan.h"

namespace swingplate::paper {

std::string ToJson(const Reproduction& r);
std::string ToMarkdown(const Reproduction& r);
// Columns: figure, curve, preset, stiffness_n_per_m, delta_phi1_percent, status.
std::string Figure4Csv(const Reproduction& r);
// A fixed-width text table; the last line ends "N scenarios in T s<suffix>".
std::string ToText(const Reproduction& r, const std::string& suffix = "");

}  // namespace swingplate::paper
