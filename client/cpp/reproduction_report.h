// Reproduction report: the paper-vs-computed table (paper_figures) as a
// terminal table, Markdown, JSON and the Figure 4 CSV, in the same layout as
// the local tool swingplate-reproduce, so the two can be compared line by line.
//
// Thread safety: pure functions.
#pragma once

#include <string>

#include "paper_figures.h"

namespace swingplate::cli {

std::string ReproductionText(const Reproduction& r);
std::string ReproductionMarkdown(const Reproduction& r);
std::string ReproductionJson(const Reproduction& r);
// Columns: figure, curve, preset, stiffness_n_per_m, delta_phi1_percent, status.
std::string Figure4Csv(const Reproduction& r);

}  // namespace swingplate::cli
