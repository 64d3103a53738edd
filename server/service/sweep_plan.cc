#include "service/sweep_plan.h"

#include <cmath>
#include <limits>
#include <utility>

#include "convert/field_paths.h"
#include "convert/scenario_conversion.h"
#include "service/axis_spacing.h"

namespace swingplate::service {
namespace {

constexpr uint64_t kMaxPoints = std::numeric_limits<uint64_t>::max();

std::string Indexed(std::string_view base, std::string_view name, size_t i) {
  return JoinFieldPath(base, std::string(name) + "[" + std::to_string(i) + "]");
}

std::string Rule(const Status& s) { return s.rule().empty() ? s.message() : s.rule(); }

// a * b, or kMaxPoints when it would not fit.
uint64_t SaturatingProduct(uint64_t a, uint64_t b) {
  if (a != 0 && b > kMaxPoints / a) return kMaxPoints;
  return a * b;
}

// Checks a spacing's bounds (violations under `field`, "sweep.axes[0].linear").
void CheckSpacing(const v1::Spacing& spacing, bool log, const std::string& field,
                  Violations* violations) {
  if (spacing.count() < 1) violations->Add(field + ".count", "must be >= 1");
  if (!std::isfinite(spacing.start())) {
    violations->Add(field + ".start", "must be a finite number");
  }
  if (!std::isfinite(spacing.stop())) violations->Add(field + ".stop", "must be a finite number");
  if (log && !(spacing.start() > 0)) {
    violations->Add(field + ".start", "must be > 0 for log spacing");
  }
  if (log && !(spacing.stop() > 0)) violations->Add(field + ".stop", "must be > 0 for log spacing");
}

// "sweep.axes[0].linear.count 4294967295" / "sweep.axes[1].list 3 values".
std::string SizeSource(const v1::Axis& axis, const std::string& where) {
  switch (axis.values_case()) {
    case v1::Axis::kLinear:
      return where + ".linear.count " + std::to_string(axis.linear().count());
    case v1::Axis::kLog:
      return where + ".log.count " + std::to_string(axis.log().count());
    default:
      return where + ".list " + std::to_string(axis.list().values_size()) + " values";
  }
}

}  // namespace

double SweepPlan::Axis::Value(uint64_t j) const {
  if (!spaced) return list[static_cast<size_t>(j)];
  return log ? LogSpacingValue(start, stop, size, j) : LinearSpacingValue(start, stop, size, j);
}

grpc::Status SweepPlan::Build(const v1::SweepSpec& spec, std::string_view prefix,
                              const ServiceLimits& limits, SweepPlan* plan,
                              const v1::PointRange* range, std::string_view range_field) {
  SweepPlan p;
  p.prefix_ = std::string(prefix);
  p.base_ = spec.base();
  p.zip_ = spec.combination() == v1::COMBINATION_ZIP;
  Violations violations;
  if (!v1::Combination_IsValid(spec.combination())) {  // it was taken as cartesian
    violations.Add(JoinFieldPath(prefix, "combination"),
                   "unknown Combination value " + std::to_string(spec.combination()));
    return violations.ToStatus();
  }
  if (spec.scenarios_size() > 0) {
    if (spec.axes_size() > 0) {
      violations.Add(JoinFieldPath(prefix, "scenarios"), "an explicit list excludes axes");
      return violations.ToStatus();
    }
    p.total_ = static_cast<uint64_t>(spec.scenarios_size());
    const std::string source = JoinFieldPath(prefix, "scenarios");
    if (grpc::Status s = p.SelectRange(range, range_field, limits, source); !s.ok()) return s;
    p.explicit_.assign(spec.scenarios().begin() + static_cast<int>(p.first_),
                       spec.scenarios().begin() + static_cast<int>(p.first_ + p.size_));
    *plan = std::move(p);
    return grpc::Status::OK;
  }
  if (spec.axes_size() == 0) {
    violations.Add(JoinFieldPath(prefix, "axes"),
                   "a sweep needs axes or an explicit scenarios list");
    return violations.ToStatus();
  }

  for (int a = 0; a < spec.axes_size(); ++a) {
    p.axes_.push_back(p.ParseAxis(spec.axes(a), static_cast<size_t>(a), &violations));
    p.fields_.push_back(p.axes_.back().field);
  }
  if (!violations.empty()) return violations.ToStatus();

  // The size before anything per point: saturating, so no count overflows it.
  uint64_t total = p.zip_ ? p.axes_.front().size : 1;
  std::string sources;
  for (size_t a = 0; a < p.axes_.size(); ++a) {
    const uint64_t n = p.axes_[a].size;
    const std::string where = Indexed(prefix, "axes", a);
    if (p.zip_ && n != total) {
      violations.Add(where, "has " + std::to_string(n) + " values but " +
                                Indexed(prefix, "axes", 0) + " has " + std::to_string(total) +
                                " (COMBINATION_ZIP needs equal lengths)");
    }
    if (!p.zip_) total = SaturatingProduct(total, n);
    sources += (a == 0   ? ""
                : p.zip_ ? ", "
                         : " x ") +
               SizeSource(spec.axes(static_cast<int>(a)), where);
  }
  if (!violations.empty()) return violations.ToStatus();
  p.total_ = total;
  if (grpc::Status s = p.SelectRange(range, range_field, limits, sources); !s.ok()) return s;
  *plan = std::move(p);
  return grpc::Status::OK;
}

grpc::Status SweepPlan::SelectRange(const v1::PointRange* range, std::string_view range_field,
                                    const ServiceLimits& limits, const std::string& sources) {
  const std::string limit = ", limit " + std::to_string(limits.max_sweep_points);
  if (total_ == kMaxPoints) {  // saturated: not even indexable
    return ResourceExhausted("max_sweep_points", "the sweep has more than " +
                                                     std::to_string(kMaxPoints - 1) + " points (" +
                                                     sources + ")" + limit);
  }
  first_ = 0;
  size_ = total_;
  if (range != nullptr) {
    const std::string field(range_field);
    first_ = range->first_point();
    if (first_ >= total_) {
      return InvalidArgument(JoinFieldPath(field, "first_point"),
                             "must be < the sweep's " + std::to_string(total_) + " points");
    }
    size_ = range->point_count() == 0 ? total_ - first_ : range->point_count();
    if (size_ > total_ - first_) {
      return InvalidArgument(JoinFieldPath(field, "point_count"),
                             "first_point " + std::to_string(first_) + " + point_count " +
                                 std::to_string(size_) + " exceeds the sweep's " +
                                 std::to_string(total_) + " points");
    }
    if (size_ > limits.max_sweep_points) {
      return ResourceExhausted("max_sweep_points",
                               field + " has " + std::to_string(size_) + " points" + limit);
    }
  }
  if (size_ > limits.max_sweep_points) {
    return ResourceExhausted("max_sweep_points", "the sweep has " + std::to_string(size_) +
                                                     " points (" + sources + ")" + limit +
                                                     "; send it in parts with point_range");
  }
  return grpc::Status::OK;
}

SweepPlan::Axis SweepPlan::ParseAxis(const v1::Axis& axis, size_t a, Violations* violations) const {
  const std::string where = Indexed(prefix_, "axes", a);
  const size_t violations_before = violations->size();
  Axis out;
  Result<std::string> path = convert::CanonicalScenarioPath(axis.field(), where + ".field");
  if (!path.ok()) {
    violations->Add(where + ".field", Rule(path.status()));
  } else {
    out.field = *path;
    for (size_t b = 0; b < axes_.size(); ++b) {
      if (axes_[b].field == out.field) {
        violations->Add(where + ".field",
                        "repeats " + Indexed(prefix_, "axes", b) + " (" + out.field + ")");
      } else if (axes_[b].field == convert::ExclusiveScenarioField(out.field)) {
        violations->Add(where + ".field", out.field + " and " + Indexed(prefix_, "axes", b) + " (" +
                                              axes_[b].field +
                                              ") are exclusive: setting one clears the other");
      }
    }
  }
  // Values checked here: every list value, a spacing's ends (the values between
  // are checked point by point in ValidatePoints).
  std::vector<double> checked;
  switch (axis.values_case()) {
    case v1::Axis::kList:
      out.list.assign(axis.list().values().begin(), axis.list().values().end());
      out.size = out.list.size();
      if (out.list.empty()) violations->Add(where + ".list.values", "must not be empty");
      for (size_t j = 0; j < out.list.size(); ++j) {
        if (!std::isfinite(out.list[j])) {
          violations->Add(Indexed(where + ".list", "values", j), "must be a finite number");
        }
      }
      checked = out.list;
      break;
    case v1::Axis::kLinear:
    case v1::Axis::kLog: {
      out.log = axis.has_log();
      const v1::Spacing& s = out.log ? axis.log() : axis.linear();
      CheckSpacing(s, out.log, where + (out.log ? ".log" : ".linear"), violations);
      out.spaced = true;
      out.start = s.start();
      out.stop = s.stop();
      out.size = s.count();
      checked = {s.start(), s.stop()};
      break;
    }
    case v1::Axis::VALUES_NOT_SET:
      violations->Add(where, "needs values: list, linear or log");
      break;
  }
  if (path.ok() && violations->size() == violations_before) {
    v1::Scenario probe;  // settable (integer fields take integral values only)
    for (double value : checked) {
      Status s = convert::SetScenarioNumber(&probe, out.field, value, where + ".field");
      if (!s.ok()) {
        violations->Add(where, "value " + FormatNumber(value) + ": " + Rule(s));
        break;
      }
    }
  }
  return out;
}

SweepPlan SweepPlan::Single(const v1::Scenario& scenario, std::string_view prefix) {
  SweepPlan p;
  p.prefix_ = std::string(prefix);
  p.single_ = true;
  p.explicit_.push_back(scenario);
  p.total_ = 1;
  p.size_ = 1;
  return p;
}

uint64_t SweepPlan::Pick(size_t a, uint64_t index) const {
  if (zip_) return index;
  for (size_t b = axes_.size(); --b > a;) index /= axes_[b].size;  // later axes vary faster
  return index % axes_[a].size;
}

Status SweepPlan::MakePoint(uint64_t index, v1::Scenario* scenario,
                            std::vector<v1::AxisValue>* parameters) const {
  if (parameters != nullptr) parameters->clear();
  if (!explicit_.empty()) {  // the range's scenarios only
    *scenario = explicit_.at(static_cast<size_t>(index - first_));
    return Status::Ok();
  }
  *scenario = base_;
  Status first_error;
  for (size_t a = 0; a < axes_.size(); ++a) {
    const double value = axes_[a].Value(Pick(a, index));
    if (parameters != nullptr) {  // every axis value, also of an invalid point
      v1::AxisValue av;
      av.set_field(axes_[a].field);
      av.set_value(value);
      parameters->push_back(std::move(av));
    }
    Status s = convert::SetScenarioNumber(scenario, axes_[a].field, value, axes_[a].field);
    if (!s.ok() && first_error.ok()) first_error = s;
  }
  return first_error;
}

v1::Scenario SweepPlan::PointScenario(uint64_t index,
                                      std::vector<v1::AxisValue>* parameters) const {
  v1::Scenario scenario;
  (void)MakePoint(index, &scenario, parameters);  // checked by ValidatePoints
  return scenario;
}

grpc::Status SweepPlan::ValidatePoints(const ServiceLimits& limits, size_t max_violations) const {
  Violations violations;
  std::vector<v1::AxisValue> parameters;
  v1::Scenario message;
  const uint64_t end = first_ + size_;
  for (uint64_t i = first_; i < end && violations.size() < max_violations; ++i) {
    Status made = MakePoint(i, &message, &parameters);
    Result<Scenario> scenario =
        made.ok() ? convert::ResolveScenario(message) : Result<Scenario>(made);
    std::string where;
    if (single_) {
      where = prefix_;
    } else if (!explicit_.empty()) {
      where = Indexed(prefix_, "scenarios", static_cast<size_t>(i));
    } else {
      where = JoinFieldPath(prefix_, "base");
    }
    if (!scenario.ok()) {
      const Status& s = scenario.status();
      bool on_axis = false;
      for (size_t a = 0; a < axes_.size() && !on_axis; ++a) {
        if (axes_[a].field == s.field()) {
          on_axis = true;
          violations.Add(Indexed(prefix_, "axes", a),
                         "value " + FormatNumber(parameters[a].value()) + " (point " +
                             std::to_string(i) + "): " + Rule(s));
        }
      }
      if (!on_axis) {
        // A base problem repeats at every point: report it once.
        const std::string field = JoinFieldPath(where, s.field());
        bool seen = false;
        for (const FieldViolation& v : violations.list()) seen = seen || v.field == field;
        if (!seen) violations.Add(s, where);
      }
      continue;
    }
    const std::string point =
        explicit_.empty() && !single_ ? prefix_ + " point " + std::to_string(i) : where;
    if (grpc::Status limit = ApplyRunLimits(&*scenario, limits, point); !limit.ok()) return limit;
  }
  return violations.ToStatus();
}

}  // namespace swingplate::service
