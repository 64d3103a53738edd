// RunSweep: a SweepHeader, then one PointResult per point as it finishes (any
// order; PointResult.index is the plan index), each message with Progress.
//
// The points run on the worker pool through a TaskWindow (at most 2 per worker
// queued or running); a finished point is pushed to the call's StreamOutlet
// and the next point starts only while the outlet's queue has room, so a slow
// reader holds the sweep back instead of growing the server's memory. Every
// point's scenario is resolved before the first runs (on a worker), so an
// invalid point fails the call with INVALID_ARGUMENT before any work.
//
// Thread safety: StartRunSweep() is called from the gRPC handler; the call's
// state is shared by its worker tasks (atomics and the outlet's mutex).
#pragma once

#include <grpcpp/grpcpp.h>

#include "service/service_environment.h"
#include "swingplate/v1/service.pb.h"

namespace swingplate::service {

grpc::ServerWriteReactor<v1::SweepResponse>* StartRunSweep(grpc::CallbackServerContext* context,
                                                           const v1::SweepRequest& request,
                                                           const ServiceEnvironment& env);

}  // namespace swingplate::service
