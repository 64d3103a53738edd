// Job results as CSV for the page's download: one row per stored point
// (GetJobResults, page by page), columns
//   index, <each axis field path>, status, tau_s, tau_last_step_s,
//   phi1_tau_deg, phi1_last_step_deg, delta_phi1_percent, max_phi1_dot_rad_s, message
// Numbers as the shortest text that reads back as the same double.
//
// Thread safety: pure functions.
#pragma once

#include <string>
#include <vector>

#include "swingplate/v1/service.pb.h"

namespace swingplate::dashboard {

// The header line for results whose axes are `fields`.
std::string CsvHeader(const std::vector<std::string>& fields);
// One line; a parameter missing from `result` leaves its cell empty.
std::string CsvRow(const swingplate::v1::PointResult& result,
                   const std::vector<std::string>& fields);

}  // namespace swingplate::dashboard
