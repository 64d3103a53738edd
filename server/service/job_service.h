// JobService (service.proto): SubmitJob, GetJob, WatchJob, CancelJob, ListJobs,
// GetJobResults over the JobManager and its JobStore, on gRPC's callback API.
//
// SubmitJob validates every point, so it runs on the control pool (not on a
// gRPC thread, and not behind the solves queued on the worker pool). WatchJob is a
// pull stream: after each write it reads the next stored results (arrival
// order, from from_index) into a bounded queue and, when it has caught up,
// sleeps until the job manager reports a new result or state change; it sends
// the job's status first and last, and ends when the job has ended.
//
// Every method authenticates the caller first (authenticator.h). A job
// belongs to the principal that submitted it: GetJob, WatchJob, CancelJob and
// GetJobResults answer NOT_FOUND for another principal's job (as for a job
// that does not exist), ListJobs lists only the caller's jobs; admins see and
// cancel all. request_id is an idempotency key per principal.
//
// Thread safety: gRPC calls the methods concurrently; the class holds only
// pointers to thread-safe objects.
#pragma once

#include "service/job_manager.h"
#include "service/service_environment.h"
#include "swingplate/v1/service.grpc.pb.h"

namespace swingplate::service {

class JobServiceImpl final : public v1::JobService::CallbackService {
 public:
  JobServiceImpl(JobManager* manager, const ServiceEnvironment* env)
      : manager_(manager), env_(env) {}

  grpc::ServerUnaryReactor* SubmitJob(grpc::CallbackServerContext* context,
                                      const v1::SubmitJobRequest* request,
                                      v1::Job* response) override;
  grpc::ServerUnaryReactor* GetJob(grpc::CallbackServerContext* context,
                                   const v1::GetJobRequest* request, v1::Job* response) override;
  grpc::ServerWriteReactor<v1::JobUpdate>* WatchJob(grpc::CallbackServerContext* context,
                                                    const v1::WatchJobRequest* request) override;
  grpc::ServerUnaryReactor* CancelJob(grpc::CallbackServerContext* context,
                                      const v1::CancelJobRequest* request,
                                      v1::Job* response) override;
  grpc::ServerUnaryReactor* ListJobs(grpc::CallbackServerContext* context,
                                     const v1::ListJobsRequest* request,
                                     v1::ListJobsResponse* response) override;
  grpc::ServerUnaryReactor* GetJobResults(grpc::CallbackServerContext* context,
                                          const v1::GetJobResultsRequest* request,
                                          v1::GetJobResultsResponse* response) override;

 private:
  JobManager* manager_;
  const ServiceEnvironment* env_;
};

}  // namespace swingplate::service
