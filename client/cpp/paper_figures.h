// Paper figures through a server: the cases of common/paper's
// ReproductionPlan as swingplate.v1 scenarios, and the measures the table
// reads from each returned v1::Summary. The plan, the rows with the paper's
// values and the report formats are shared with the local tool
// swingplate-reproduce (common/paper), so the two print the same table.
//
// Thread safety: pure functions.
#pragma once

#include <string>

#include "paper/reproduction_plan.h"
#include "swingplate/v1/scenario.pb.h"

namespace swingplate::cli {

// The paper's section 4 scenario for a preset (by name).
v1::Scenario PaperScenario(const std::string& preset, double stiffness, double delta_l,
                           double delta_b, double damping = 0.1, double friction_radius = 0.025,
                           double friction_torque = 0.0);
v1::Scenario ToScenario(const paper::Case& c);

paper::RunMeasures MeasuresOf(const v1::Summary& s);

}  // namespace swingplate::cli
