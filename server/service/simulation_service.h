// SimulationService (service.proto): Simulate, Evaluate, RunSweep and
// GetModelInfo on gRPC's callback API. Each method hands its call to its own
// handler (simulate_stream.h, evaluate_call.h, sweep_stream.h); this class only
// dispatches.
//
// Thread safety: gRPC calls the methods concurrently; the class holds only
// const state (the environment and the model info built at construction).
#pragma once

#include "service/service_environment.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace swingplate::service {

class SimulationServiceImpl final : public v1::SimulationService::CallbackService {
 public:
  explicit SimulationServiceImpl(const ServiceEnvironment* env);

  grpc::ServerWriteReactor<v1::SimulateResponse>* Simulate(
      grpc::CallbackServerContext* context, const v1::SimulateRequest* request) override;
  grpc::ServerUnaryReactor* Evaluate(grpc::CallbackServerContext* context,
                                     const v1::EvaluateRequest* request,
                                     v1::EvaluateResponse* response) override;
  grpc::ServerWriteReactor<v1::SweepResponse>* RunSweep(grpc::CallbackServerContext* context,
                                                        const v1::SweepRequest* request) override;
  grpc::ServerUnaryReactor* GetModelInfo(grpc::CallbackServerContext* context,
                                         const v1::GetModelInfoRequest* request,
                                         v1::ModelInfo* response) override;

 private:
  const ServiceEnvironment* env_;
  const v1::ModelInfo model_info_;
};

}  // namespace swingplate::service
