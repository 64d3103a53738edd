// SweepPlan: the expansion of a SweepSpec into numbered points. Points are not
// stored: point i's scenario is rebuilt from the base and the axis values on
// demand, so a 100,000-point sweep costs only its axes' value lists, and a job
// resumed after a restart numbers its points exactly as before.
//
// Expansion: each axis is a value list, linear spacing start + j (stop-start)
// / (count-1), or log (geometric) spacing start (stop/start)^(j/(count-1)),
// stop inclusive (count 1: start only). CARTESIAN takes every combination with
// the last axis varying fastest; ZIP takes the j-th values of all axes
// (equal lengths required); an explicit `scenarios` list is taken as it is.
// Axis fields are canonical scenario paths or aliases (convert/field_paths.h).
//
// Thread safety: immutable after Build(); const methods may run concurrently.
#pragma once

#include <grpcpp/support/status.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "service/rpc_errors.h"
#include "service/service_limits.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

class SweepPlan {
 public:
  // Checks the spec's structure and every axis value (not yet the points'
  // scenarios: see ValidatePoints). `prefix` is the request field ("sweep").
  // INVALID_ARGUMENT or RESOURCE_EXHAUSTED (max_sweep_points) on failure.
  static grpc::Status Build(const v1::SweepSpec& spec, std::string_view prefix,
                            const ServiceLimits& limits, SweepPlan* plan);
  // A single scenario as a one-point plan (jobs); `prefix` e.g. "scenario".
  static SweepPlan Single(const v1::Scenario& scenario, std::string_view prefix);

  uint64_t size() const { return size_; }
  // Canonical axis field paths, in axis order (empty for explicit lists).
  const std::vector<std::string>& fields() const { return fields_; }

  // Point i's scenario message; `parameters` (optional) gets its axis values.
  v1::Scenario PointScenario(uint64_t index, std::vector<v1::AxisValue>* parameters) const;

  // Resolves every point (and checks the run limits), reporting up to
  // `max_violations` invalid points as request fields: an axis field's problem
  // at "<prefix>.axes[a]" (with the point and value), others at
  // "<prefix>.base.<field>" or "<prefix>.scenarios[i].<field>".
  grpc::Status ValidatePoints(const ServiceLimits& limits, size_t max_violations = 10) const;

 private:
  struct Axis {
    std::string field;  // canonical path
    std::vector<double> values;
  };

  std::string prefix_;
  bool single_ = false;  // the plan of one scenario (prefix names it)
  v1::Scenario base_;
  std::vector<Axis> axes_;
  bool zip_ = false;
  std::vector<v1::Scenario> explicit_;
  std::vector<std::string> fields_;
  uint64_t size_ = 0;
};

}  // namespace swingplate::service
