#include "service/evaluate_call.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "convert/field_paths.h"
#include "convert/model_info.h"
#include "convert/scenario_conversion.h"
#include "service/call_guard.h"
#include "service/call_log.h"
#include "service/evaluate_cost.h"
#include "service/rpc_errors.h"
#include "service/scenario_run.h"
#include "service/task_window.h"
#include "sync/mutex.h"

namespace swingplate::service {
namespace {

constexpr double kDefaultRelativeStep = 1e-4;

// One derivative: runs `plus` and `minus` (indices into the run list) were
// made with the parameter at plus_value and minus_value. The names are
// indices into the request's lists (a plan may have many entries).
struct DerivativePlan {
  size_t scenario = 0;
  int output = 0;     // sensitivity.outputs[output]
  int parameter = 0;  // sensitivity.parameters[parameter]
  size_t plus = 0, minus = 0;
  double plus_value = 0, minus_value = 0;
};

struct RunSpec {
  Scenario scenario;
  std::string label;
  v1::Summary summary;
};

class EvaluateReactor final : public grpc::ServerUnaryReactor {
 public:
  EvaluateReactor(const v1::EvaluateRequest& request, v1::EvaluateResponse* response,
                  const ServiceEnvironment& env)
      : request_(request),
        response_(response),
        env_(env),
        record_("Evaluate", static_cast<uint64_t>(request.scenarios_size())) {}

  void Start() {
    if (grpc::Status s = Guard("Evaluate", [this] { return Plan(); }); !s.ok()) {
      return FinishWith(s);
    }
    std::shared_ptr<TaskWindow> window;
    if (grpc::Status s = Guard("Evaluate", [&] { window = MakeWindow(); }); !s.ok()) {
      return FinishWith(s);
    }
    {
      MutexLock lock(&window_mu_);
      window_ = window;
    }
    window->Pump();  // may finish the call: no member access after this
  }

  void OnCancel() override { StopRuns(); }

  void OnDone() override {
    record_.Done(status_);
    delete this;
  }

 private:
  std::shared_ptr<TaskWindow> MakeWindow() {
    std::vector<uint64_t> items(runs_.size());
    std::iota(items.begin(), items.end(), uint64_t{0});
    return TaskWindow::Create(
        env_.pool, std::move(items), env_.pool->size() + 1,
        [this](uint64_t i) {
          RunSpec& run = runs_[i];
          grpc::Status s = Guard(
              "Evaluate run", [&] { run.summary = RunToSummary(run.scenario, run.label, &stop_); });
          if (!s.ok()) Fail(std::move(s));
        },
        [this](bool stopped) { Complete(stopped); });
  }

  // A run failed: the call ends with `status` (the first failure) once the
  // runs in flight have returned.
  void Fail(grpc::Status status) {
    {
      MutexLock lock(&window_mu_);
      if (failure_.ok()) failure_ = std::move(status);
    }
    StopRuns();
  }

  void StopRuns() {
    stop_.store(true);
    std::shared_ptr<TaskWindow> window;
    {
      MutexLock lock(&window_mu_);
      window = window_;
    }
    if (window) window->Stop();
  }

  grpc::Status Plan() {
    // Cost before work: counts and lengths only.
    if (grpc::Status s = CheckEvaluateCost(request_, env_.limits); !s.ok()) return s;
    const int n = request_.scenarios_size();
    Violations violations;
    if (n == 0) violations.Add("scenarios", "at least one scenario is required");
    const v1::SensitivityRequest& sens = request_.sensitivity();
    const double relative_step =
        sens.relative_step() == 0 ? kDefaultRelativeStep : sens.relative_step();
    if (!std::isfinite(relative_step) || !(relative_step > 0) || relative_step > 0.5) {
      violations.Add("sensitivity.relative_step", "must be in (0, 0.5] (0 = default 1e-4)");
    }
    if (sens.parameters_size() > 0 && sens.outputs_size() == 0) {
      violations.Add("sensitivity.outputs", "at least one output is required with parameters");
    }
    if (sens.outputs_size() > 0 && sens.parameters_size() == 0) {
      violations.Add("sensitivity.parameters", "at least one parameter is required with outputs");
    }
    std::vector<std::string> paths;
    for (int p = 0; p < sens.parameters_size(); ++p) {
      const std::string field = "sensitivity.parameters[" + std::to_string(p) + "]";
      Result<std::string> path = convert::CanonicalScenarioPath(sens.parameters(p), field);
      if (path.ok()) {
        paths.push_back(*path);
      } else {
        violations.Add(
            field, path.status().rule().empty() ? path.status().message() : path.status().rule());
      }
    }
    // Output paths are checked against a summary that has every entry.
    static const v1::Summary probe = [] {
      Summary s;
      s.semicycle_end_times.assign(1000, 0.0);  // stop.semicycles <= 1000
      s.semicycle_end_phi1.assign(1000, 0.0);
      return convert::ToMessage(s);
    }();
    for (int o = 0; o < sens.outputs_size(); ++o) {
      const std::string field = "sensitivity.outputs[" + std::to_string(o) + "]";
      Result<double> value = convert::GetSummaryNumber(probe, sens.outputs(o), field);
      if (!value.ok()) {
        violations.Add(field, value.status().rule().empty() ? value.status().message()
                                                            : value.status().rule());
      }
    }
    if (!violations.empty()) return violations.ToStatus();

    for (int i = 0; i < n; ++i) {
      const std::string where = "scenarios[" + std::to_string(i) + "]";
      const v1::Scenario& message = request_.scenarios(i);
      Result<Scenario> scenario = convert::ResolveScenario(message);
      if (!scenario.ok()) {
        violations.Add(scenario.status(), where);
        continue;
      }
      if (grpc::Status limit = ApplyRunLimits(&*scenario, env_.limits, where); !limit.ok())
        return limit;
      const size_t base = runs_.size();
      base_runs_.push_back(base);
      runs_.push_back({std::move(scenario).value(), message.label(), {}});
      for (size_t p = 0; p < paths.size(); ++p) {
        PlanDerivatives(i, message, base, paths[p], static_cast<int>(p), relative_step,
                        &violations);
      }
    }
    return violations.ToStatus();
  }

  // Adds the perturbed runs of one parameter of scenario i and one plan per output.
  void PlanDerivatives(int i, const v1::Scenario& message, size_t base, const std::string& path,
                       int parameter, double relative_step, Violations* violations) {
    const std::string field = "scenarios[" + std::to_string(i) + "]." + path;
    Result<double> value = convert::GetScenarioNumber(message, path);
    if (!value.ok()) {
      violations->Add(value.status(), "scenarios[" + std::to_string(i) + "]");
      return;
    }
    const double v = *value;
    // `path` is canonical; at 0 the step is relative to the parameter's scale.
    const double h = relative_step * (v == 0 ? convert::TypicalScale(path) : std::abs(v));
    auto perturbed = [&](double x) -> std::optional<size_t> {
      v1::Scenario copy = message;
      if (!convert::SetScenarioNumber(&copy, path, x, field).ok()) return std::nullopt;
      Result<Scenario> s = convert::ResolveScenario(copy);
      if (!s.ok() || !ApplyRunLimits(&*s, env_.limits, field).ok()) return std::nullopt;
      runs_.push_back({std::move(s).value(), message.label(), {}});
      return runs_.size() - 1;
    };
    std::optional<size_t> plus = perturbed(v + h);
    std::optional<size_t> minus = perturbed(v - h);
    if (!plus && !minus) {
      violations->Add(field, "cannot be perturbed by +-" + FormatNumber(h) +
                                 " for sensitivities (both neighbours are invalid)");
      return;
    }
    for (int o = 0; o < request_.sensitivity().outputs_size(); ++o) {
      DerivativePlan d;
      d.scenario = static_cast<size_t>(i);
      d.output = o;
      d.parameter = parameter;
      d.plus = plus.value_or(base);
      d.plus_value = plus ? v + h : v;
      d.minus = minus.value_or(base);
      d.minus_value = minus ? v - h : v;
      derivatives_.push_back(std::move(d));
    }
  }

  // Runs on the worker that finished the last run (or on the cancelling thread).
  void Complete(bool stopped) {
    grpc::Status failure;
    {
      MutexLock lock(&window_mu_);
      failure = failure_;
    }
    if (!failure.ok()) return FinishWith(std::move(failure));
    if (stopped || stop_.load()) {
      return FinishWith(grpc::Status(grpc::StatusCode::CANCELLED, "call cancelled"));
    }
    grpc::Status status = Guard("Evaluate", [this] { return BuildResponse(); });
    if (!status.ok()) response_->Clear();
    FinishWith(std::move(status));
  }

  grpc::Status BuildResponse() {
    // Derivatives read the base summaries before they move into the response.
    std::vector<std::vector<v1::Sensitivity>> derivatives(base_runs_.size());
    for (const DerivativePlan& d : derivatives_) derivatives[d.scenario].push_back(Derivative(d));
    std::vector<size_t> next(base_runs_.size(), 0);
    std::vector<v1::EvaluateResult*> results;
    for (size_t s = 0; s < base_runs_.size(); ++s) {
      v1::EvaluateResult* result = response_->add_results();
      *result->mutable_summary() = std::move(runs_[base_runs_[s]].summary);
      results.push_back(result);
    }
    for (const DerivativePlan& d : derivatives_) {
      v1::Sensitivity* s = results[d.scenario]->add_sensitivities();
      *s = std::move(derivatives[d.scenario][next[d.scenario]++]);
      s->set_output(request_.sensitivity().outputs(d.output));
      s->set_parameter(request_.sensitivity().parameters(d.parameter));
    }
    const uint64_t bytes = response_->ByteSizeLong();
    if (bytes > env_.limits.max_message_bytes) {
      return ResourceExhausted(
          "max_message_bytes",
          "the response would take " + std::to_string(bytes) + " bytes, limit " +
              std::to_string(env_.limits.max_message_bytes) + "; send fewer scenarios per call");
    }
    return grpc::Status::OK;
  }

  // The difference quotient, or NaN with the reason: a perturbed run that
  // did not end OK, or an output it does not report.
  v1::Sensitivity Derivative(const DerivativePlan& d) const {
    v1::Sensitivity result;
    result.set_step(d.plus_value - d.minus_value);
    result.set_derivative(std::numeric_limits<double>::quiet_NaN());
    const std::string& output = request_.sensitivity().outputs(d.output);
    const std::string& parameter = request_.sensitivity().parameters(d.parameter);
    const std::pair<size_t, double> sides[] = {{d.plus, d.plus_value}, {d.minus, d.minus_value}};
    double values[2] = {0, 0};
    for (int side = 0; side < 2; ++side) {
      const v1::Summary& run = runs_[sides[side].first].summary;
      const std::string which =
          "the run with " + parameter + " = " + FormatNumber(sides[side].second);
      if (run.status() != v1::RUN_STATUS_OK) {
        result.set_status(run.status());
        result.set_message(which + " ended " + v1::RunStatus_Name(run.status()) +
                           (run.message().empty() ? "" : ": " + run.message()));
        return result;
      }
      Result<double> value = convert::GetSummaryNumber(run, output, "output");
      if (!value.ok()) {
        result.set_status(v1::RUN_STATUS_INVALID);
        result.set_message(which + " reports no " + output + ": " + value.status().message());
        return result;
      }
      values[side] = *value;
    }
    result.set_status(v1::RUN_STATUS_OK);
    result.set_derivative((values[0] - values[1]) / (d.plus_value - d.minus_value));
    return result;
  }

  void FinishWith(grpc::Status status) {
    status_ = status;
    Finish(std::move(status));
  }

  const v1::EvaluateRequest& request_;
  v1::EvaluateResponse* response_;
  const ServiceEnvironment& env_;
  CallRecord record_;
  std::atomic<bool> stop_{false};
  std::vector<RunSpec> runs_;
  std::vector<DerivativePlan> derivatives_;
  std::vector<size_t> base_runs_;  // per scenario: its unperturbed run
  Mutex window_mu_;
  std::shared_ptr<TaskWindow> window_ GUARDED_BY(window_mu_);
  grpc::Status failure_ GUARDED_BY(window_mu_);  // the first run that threw
  grpc::Status status_;
};

}  // namespace

grpc::ServerUnaryReactor* StartEvaluate(grpc::CallbackServerContext* /*context*/,
                                        const v1::EvaluateRequest& request,
                                        v1::EvaluateResponse* response,
                                        const ServiceEnvironment& env) {
  auto* reactor = new EvaluateReactor(request, response, env);
  reactor->Start();
  return reactor;
}

}  // namespace swingplate::service
