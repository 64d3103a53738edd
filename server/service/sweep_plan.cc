#include "service/sweep_plan.h"

#include <cmath>
#include <utility>

#include "convert/field_paths.h"
#include "convert/scenario_conversion.h"

namespace swingplate::service {
namespace {

std::string Indexed(std::string_view base, std::string_view name, size_t i) {
  return JoinFieldPath(base, std::string(name) + "[" + std::to_string(i) + "]");
}

// Spacing values; violations under `field` ("sweep.axes[0].linear").
std::vector<double> Spaced(const v1::Spacing& spacing, bool log, const std::string& field,
                           Violations* violations) {
  std::vector<double> values;
  const double start = spacing.start(), stop = spacing.stop();
  if (spacing.count() < 1) {
    violations->Add(field + ".count", "must be >= 1");
    return values;
  }
  if (!std::isfinite(start)) violations->Add(field + ".start", "must be a finite number");
  if (!std::isfinite(stop)) violations->Add(field + ".stop", "must be a finite number");
  if (log && !(start > 0)) violations->Add(field + ".start", "must be > 0 for log spacing");
  if (log && !(stop > 0)) violations->Add(field + ".stop", "must be > 0 for log spacing");
  if (!violations->empty()) return values;
  const uint32_t n = spacing.count();
  values.reserve(n);
  for (uint32_t j = 0; j < n; ++j) {
    const double f = n == 1 ? 0.0 : static_cast<double>(j) / static_cast<double>(n - 1);
    values.push_back(log ? start * std::pow(stop / start, f) : start + f * (stop - start));
  }
  if (n > 1) values.back() = stop;  // inclusive, exactly
  return values;
}

}  // namespace

grpc::Status SweepPlan::Build(const v1::SweepSpec& spec, std::string_view prefix,
                              const ServiceLimits& limits, SweepPlan* plan) {
  SweepPlan p;
  p.prefix_ = std::string(prefix);
  p.base_ = spec.base();
  p.zip_ = spec.combination() == v1::COMBINATION_ZIP;
  Violations violations;
  if (spec.scenarios_size() > 0) {
    if (spec.axes_size() > 0) {
      violations.Add(JoinFieldPath(prefix, "scenarios"), "an explicit list excludes axes");
    }
    if (static_cast<uint64_t>(spec.scenarios_size()) > limits.max_sweep_points) {
      return ResourceExhausted("max_sweep_points", std::to_string(spec.scenarios_size()) +
                                                       " points, limit " +
                                                       std::to_string(limits.max_sweep_points));
    }
    p.explicit_.assign(spec.scenarios().begin(), spec.scenarios().end());
    p.size_ = p.explicit_.size();
    if (!violations.empty()) return violations.ToStatus();
    *plan = std::move(p);
    return grpc::Status::OK;
  }
  if (spec.axes_size() == 0) {
    violations.Add(JoinFieldPath(prefix, "axes"),
                   "a sweep needs axes or an explicit scenarios list");
    return violations.ToStatus();
  }

  for (int a = 0; a < spec.axes_size(); ++a) {
    const v1::Axis& axis = spec.axes(a);
    const std::string where = Indexed(prefix, "axes", static_cast<size_t>(a));
    Result<std::string> path = convert::CanonicalScenarioPath(axis.field(), where + ".field");
    Axis out;
    if (!path.ok()) {
      violations.Add(where + ".field",
                     path.status().rule().empty() ? path.status().message() : path.status().rule());
    } else {
      out.field = *path;
      for (size_t b = 0; b < p.axes_.size(); ++b) {
        if (p.axes_[b].field == out.field) {
          violations.Add(where + ".field",
                         "repeats " + Indexed(prefix, "axes", b) + " (" + out.field + ")");
        }
      }
    }
    switch (axis.values_case()) {
      case v1::Axis::kList:
        out.values.assign(axis.list().values().begin(), axis.list().values().end());
        if (out.values.empty()) violations.Add(where + ".list.values", "must not be empty");
        for (size_t j = 0; j < out.values.size(); ++j) {
          if (!std::isfinite(out.values[j])) {
            violations.Add(Indexed(where + ".list", "values", j), "must be a finite number");
          }
        }
        break;
      case v1::Axis::kLinear:
        out.values = Spaced(axis.linear(), false, where + ".linear", &violations);
        break;
      case v1::Axis::kLog:
        out.values = Spaced(axis.log(), true, where + ".log", &violations);
        break;
      case v1::Axis::VALUES_NOT_SET:
        violations.Add(where, "needs values: list, linear or log");
        break;
    }
    // Each value must be settable (integer fields take integral values only).
    if (path.ok()) {
      for (size_t j = 0; j < out.values.size(); ++j) {
        v1::Scenario probe = p.base_;
        Status s = convert::SetScenarioNumber(&probe, out.field, out.values[j], where + ".field");
        if (!s.ok()) {
          violations.Add(where, "value " + FormatNumber(out.values[j]) + ": " +
                                    (s.rule().empty() ? s.message() : s.rule()));
          break;
        }
      }
    }
    p.fields_.push_back(out.field);
    p.axes_.push_back(std::move(out));
  }
  if (!violations.empty()) return violations.ToStatus();

  if (p.zip_) {
    const size_t n = p.axes_.front().values.size();
    for (size_t a = 1; a < p.axes_.size(); ++a) {
      if (p.axes_[a].values.size() != n) {
        violations.Add(Indexed(prefix, "axes", a),
                       "has " + std::to_string(p.axes_[a].values.size()) + " values but " +
                           Indexed(prefix, "axes", 0) + " has " + std::to_string(n) +
                           " (COMBINATION_ZIP needs equal lengths)");
      }
    }
    if (!violations.empty()) return violations.ToStatus();
    p.size_ = n;
  } else {
    // Stops multiplying once over the limit (so the product cannot overflow).
    uint64_t total = 1;
    for (const Axis& axis : p.axes_) {
      total *= axis.values.size();
      if (total > limits.max_sweep_points) break;
    }
    p.size_ = total;
  }
  if (p.size_ > limits.max_sweep_points) {
    return ResourceExhausted("max_sweep_points", "the sweep has " +
                                                     std::string(p.zip_ ? "" : "at least ") +
                                                     std::to_string(p.size_) + " points, limit " +
                                                     std::to_string(limits.max_sweep_points));
  }
  *plan = std::move(p);
  return grpc::Status::OK;
}

SweepPlan SweepPlan::Single(const v1::Scenario& scenario, std::string_view prefix) {
  SweepPlan p;
  p.prefix_ = std::string(prefix);
  p.single_ = true;
  p.explicit_.push_back(scenario);
  p.size_ = 1;
  return p;
}

v1::Scenario SweepPlan::PointScenario(uint64_t index,
                                      std::vector<v1::AxisValue>* parameters) const {
  if (parameters != nullptr) parameters->clear();
  if (!explicit_.empty()) return explicit_.at(static_cast<size_t>(index));
  v1::Scenario scenario = base_;
  std::vector<size_t> picks(axes_.size());
  if (zip_) {
    for (size_t a = 0; a < axes_.size(); ++a) picks[a] = static_cast<size_t>(index);
  } else {
    uint64_t rest = index;
    for (size_t a = axes_.size(); a-- > 0;) {
      const uint64_t n = axes_[a].values.size();
      picks[a] = static_cast<size_t>(rest % n);
      rest /= n;
    }
  }
  for (size_t a = 0; a < axes_.size(); ++a) {
    const double value = axes_[a].values[picks[a]];
    // Checked in Build(): every axis value is settable.
    (void)convert::SetScenarioNumber(&scenario, axes_[a].field, value, axes_[a].field);
    if (parameters != nullptr) {
      v1::AxisValue av;
      av.set_field(axes_[a].field);
      av.set_value(value);
      parameters->push_back(std::move(av));
    }
  }
  return scenario;
}

grpc::Status SweepPlan::ValidatePoints(const ServiceLimits& limits, size_t max_violations) const {
  Violations violations;
  std::vector<v1::AxisValue> parameters;
  for (uint64_t i = 0; i < size_ && violations.size() < max_violations; ++i) {
    const v1::Scenario message = PointScenario(i, &parameters);
    Result<Scenario> scenario = convert::ResolveScenario(message);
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
                             std::to_string(i) +
                             "): " + (s.rule().empty() ? s.message() : s.rule()));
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
    if (grpc::Status limit = CheckRunLimits(*scenario, limits, point); !limit.ok()) return limit;
  }
  return violations.ToStatus();
}

}  // namespace swingplate::service
