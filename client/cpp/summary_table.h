// Summary table: a Summary (and the stream header's initial state) for a
// person reading a terminal: the semicycle, Delta phi1, the member force
// analysis (docs/model.md reading 4), force extremes and solver statistics.
//
// Thread safety: pure function.
#pragma once

#include <ostream>

#include "swingplate/v1/service.pb.h"

namespace swingplate::cli {

void PrintSummaryTable(std::ostream& out, const v1::Summary& summary);

}  // namespace swingplate::cli
