// PaperFigures: the paper's figures (common/paper's ReproductionPlan) run
// in-process by the solver, under both presets, on threads of its own.
//
// Thread safety: ComputeReproduction is reentrant.
#pragma once

#include "paper/reproduction_plan.h"
#include "solver/scenario.h"
#include "solver/summary.h"

namespace swingplate::reproduction {

Preset PresetAt(int index);  // 0: paper_reproduction, 1: as_printed

// The paper's section 4 scenario for a preset.
Scenario PaperScenario(Preset preset, double stiffness, double delta_l, double delta_b,
                       double damping = 0.1, double friction_radius = 0.025,
                       double friction_torque = 0.0);
Scenario ToScenario(const paper::Case& c);

// What the table reads from one run.
paper::RunMeasures MeasuresOf(const Summary& s);

paper::Reproduction ComputeReproduction(int stiffness_points, int threads);

}  // namespace swingplate::reproduction
