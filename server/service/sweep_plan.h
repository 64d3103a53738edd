// SweepPlan: the expansion of a SweepSpec into numbered points. Neither points
// nor axes are materialised: point i's axis values are computed from its index
// (an axis' value list, or its spacing's start, stop and count), so a plan
// costs only the request it came from, whatever its counts, and a job resumed
// after a restart numbers its points exactly as before.
//
// Expansion: each axis is a value list, linear or log spacing (values in
// service/axis_spacing.h). CARTESIAN takes every combination with the last
// axis varying fastest; ZIP takes the j-th values of all axes (equal lengths
// required); an explicit `scenarios` list is taken as it is. Axis fields are
// canonical scenario paths or aliases (convert/field_paths.h).
//
// Cost: Build() is O(request size); the number of points is computed with
// saturating arithmetic and checked against max_sweep_points before anything
// per point is allocated or run. ValidatePoints() resolves each point once:
// at most max_sweep_points resolutions.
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
  // Checks the spec's structure, the size and the axis values it can check
  // without expanding (lists, spacing bounds); the points' scenarios are
  // checked by ValidatePoints. `prefix` is the request field ("sweep").
  // INVALID_ARGUMENT or RESOURCE_EXHAUSTED (max_sweep_points) on failure.
  // `range` (optional; `range_field` names it, "point_range") selects points
  // of the sweep (service.proto, PointRange); max_sweep_points limits the
  // plan's points, i.e. the range.
  static grpc::Status Build(const v1::SweepSpec& spec, std::string_view prefix,
                            const ServiceLimits& limits, SweepPlan* plan,
                            const v1::PointRange* range = nullptr,
                            std::string_view range_field = "point_range");
  // A single scenario as a one-point plan (jobs); `prefix` e.g. "scenario".
  static SweepPlan Single(const v1::Scenario& scenario, std::string_view prefix);

  // Points of the plan: indices first() .. first() + size() - 1 of the
  // sweep's total() points (the whole sweep without a range).
  uint64_t size() const { return size_; }
  uint64_t first() const { return first_; }
  uint64_t total() const { return total_; }
  // Canonical axis field paths, in axis order (empty for explicit lists).
  const std::vector<std::string>& fields() const { return fields_; }

  // Point `index`'s scenario message; `parameters` (optional) gets its axis
  // values. For a point ValidatePoints accepted.
  v1::Scenario PointScenario(uint64_t index, std::vector<v1::AxisValue>* parameters) const;

  // Resolves every point (and checks the run limits), stopping after
  // `max_violations` problems, reported as request fields: an axis field's
  // problem at "<prefix>.axes[a]" (with the point and value), others at
  // "<prefix>.base.<field>" or "<prefix>.scenarios[i].<field>".
  grpc::Status ValidatePoints(const ServiceLimits& limits, size_t max_violations = 10) const;

 private:
  struct Axis {
    std::string field;         // canonical path
    std::vector<double> list;  // a value list (bounded by the request's size)
    bool spaced = false;       // else: `list`
    bool log = false;
    double start = 0, stop = 0;
    uint64_t size = 0;
    double Value(uint64_t j) const;
  };

  // Sets first_ and size_ from the range over total_, within the limit;
  // `sources` says where a too large total comes from.
  grpc::Status SelectRange(const v1::PointRange* range, std::string_view range_field,
                           const ServiceLimits& limits, const std::string& sources);
  // Spec axis `a` (index a of the request) checked against the axes before it.
  Axis ParseAxis(const v1::Axis& axis, size_t a, Violations* violations) const;
  // Axis a's value index at point `index`.
  uint64_t Pick(size_t a, uint64_t index) const;
  // Point `index`'s scenario: the axis value that cannot be set (an integer
  // field's fraction) is named by the failed status' field ("axes[a]").
  Status MakePoint(uint64_t index, v1::Scenario* scenario,
                   std::vector<v1::AxisValue>* parameters) const;

  std::string prefix_;
  bool single_ = false;  // the plan of one scenario (prefix names it)
  v1::Scenario base_;
  std::vector<Axis> axes_;
  bool zip_ = false;
  std::vector<v1::Scenario> explicit_;
  std::vector<std::string> fields_;
  uint64_t total_ = 0;
  uint64_t first_ = 0;
  uint64_t size_ = 0;
};

}  // namespace swingplate::service
