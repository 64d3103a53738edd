// FigureReport: the reproduction as JSON, Markdown and CSV (Figure 4 data for
// plotting). Plain string formatting; no I/O of its own.
//
// Thread safety: pure functions.
#pragma once

#include <string>

#include "reproduction/paper_figures.h"

namespace swingplate::reproduction {

std::string ToJson(const Reproduction& r);
std::string ToMarkdown(const Reproduction& r);
// Columns: figure, curve, preset, stiffness_n_per_m, delta_phi1_percent, status.
std::string Figure4Csv(const Reproduction& r);
// A fixed-width text table for the terminal.
std::string ToText(const Reproduction& r);

}  // namespace swingplate::reproduction
