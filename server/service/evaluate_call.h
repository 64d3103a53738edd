// Evaluate: a batch of scenarios run in parallel on the worker pool, summaries
// returned in request order; optionally the sensitivities d output / d
// parameter by central differences: for a parameter value v the step is
// h = relative_step * |v| (relative_step itself when v = 0) and the derivative
// (out(v + h) - out(v - h)) / 2h. When v - h (or v + h) is outside the
// parameter's valid range, the one-sided difference with the unperturbed run
// is used instead. A derivative is NaN when a run it needs did not end with
// RUN_STATUS_OK (no silently wrong numbers).
//
// Cost before work: the runs and the response size are bounded from the
// request's counts before anything is resolved or run (evaluate_cost.h).
//
// Thread safety: StartEvaluate() is called from the gRPC handler; the call's
// state is shared by its worker tasks under the rules of task_window.h.
#pragma once

#include <grpcpp/grpcpp.h>

#include "service/service_environment.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

grpc::ServerUnaryReactor* StartEvaluate(grpc::CallbackServerContext* context,
                                        const v1::EvaluateRequest& request,
                                        v1::EvaluateResponse* response,
                                        const ServiceEnvironment& env);

}  // namespace swingplate::service
