#include "service/simulation_service.h"

#include "convert/model_info.h"
#include "service/authenticator.h"
#include "service/call_guard.h"
#include "service/evaluate_call.h"
#include "service/simulate_stream.h"
#include "service/sweep_stream.h"

namespace swingplate::service {
namespace {

v1::ModelInfo ModelInfoWithLimits(const ServiceLimits& limits) {
  v1::ModelInfo info = convert::BuildModelInfo();
  *info.mutable_limits() = limits.ToMessage();
  return info;
}

}  // namespace

SimulationServiceImpl::SimulationServiceImpl(const ServiceEnvironment* env)
    : env_(env), model_info_(ModelInfoWithLimits(env->limits)) {}

grpc::ServerWriteReactor<v1::SimulateResponse>* SimulationServiceImpl::Simulate(
    grpc::CallbackServerContext* context, const v1::SimulateRequest* request) {
  return GuardStreamStart<v1::SimulateResponse>("Simulate", [&] {
    Principal caller;
    if (grpc::Status s = env_->auth->Authenticate(*context, &caller); !s.ok()) {
      return RefusedStream<v1::SimulateResponse>("Simulate", std::move(s));
    }
    return StartSimulate(context, *request, *env_);
  });
}

grpc::ServerUnaryReactor* SimulationServiceImpl::Evaluate(grpc::CallbackServerContext* context,
                                                          const v1::EvaluateRequest* request,
                                                          v1::EvaluateResponse* response) {
  return GuardUnaryStart(context, "Evaluate", [&] {
    Principal caller;
    if (grpc::Status s = env_->auth->Authenticate(*context, &caller); !s.ok()) {
      return FinishUnary(context, "Evaluate", [&] { return s; });
    }
    return StartEvaluate(context, *request, response, *env_);
  });
}

grpc::ServerWriteReactor<v1::SweepResponse>* SimulationServiceImpl::RunSweep(
    grpc::CallbackServerContext* context, const v1::SweepRequest* request) {
  return GuardStreamStart<v1::SweepResponse>("RunSweep", [&] {
    Principal caller;
    if (grpc::Status s = env_->auth->Authenticate(*context, &caller); !s.ok()) {
      return RefusedStream<v1::SweepResponse>("RunSweep", std::move(s));
    }
    return StartRunSweep(context, *request, *env_);
  });
}

grpc::ServerUnaryReactor* SimulationServiceImpl::GetModelInfo(
    grpc::CallbackServerContext* context, const v1::GetModelInfoRequest* /*request*/,
    v1::ModelInfo* response) {
  return FinishUnary(context, "GetModelInfo", [&] {
    Principal caller;
    if (grpc::Status s = env_->auth->Authenticate(*context, &caller); !s.ok()) return s;
    *response = model_info_;
    return grpc::Status::OK;
  });
}

}  // namespace swingplate::service
