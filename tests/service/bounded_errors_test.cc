// Bounded errors and validation (issue 9.7), against real servers: client
// text comes back only as a short excerpt (a 1 MB job id used to come back
// as a 1 MB status message, which standard clients report as "metadata size
// exceeds limit" instead of the real code), BadRequest details are capped,
// ListJobs validates its state filter, and a bad TLS file is named.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "service/rpc_errors.h"
#include "service_test_support.h"

namespace swingplate::testing {
namespace {

const std::string kHuge(1 << 20, 'j');  // 1 MiB of client text
constexpr size_t kShortMessage = 512;

void ExpectShort(const grpc::Status& status, grpc::StatusCode code, const char* what) {
  EXPECT_EQ(status.error_code(), code) << what << ": " << status.error_message().substr(0, 200);
  EXPECT_LT(status.error_message().size(), kShortMessage) << what;
  EXPECT_LT(status.error_details().size(), 4 * kShortMessage) << what;
  EXPECT_NE(status.error_message().find("(1048576 bytes)"), std::string::npos)
      << what << ": " << status.error_message().substr(0, 200);
}

TEST(BoundedErrorsTest, AHugeJobIdAnswersNotFoundWithAShortMessage) {
  InProcessServer server;
  v1::Job job;
  {
    grpc::ClientContext context;
    v1::GetJobRequest request;
    request.set_job_id(kHuge);
    ExpectShort(server.jobs().GetJob(&context, request, &job), grpc::StatusCode::NOT_FOUND,
                "GetJob");
  }
  {
    grpc::ClientContext context;
    v1::CancelJobRequest request;
    request.set_job_id(kHuge);
    ExpectShort(server.jobs().CancelJob(&context, request, &job), grpc::StatusCode::NOT_FOUND,
                "CancelJob");
  }
  {
    grpc::ClientContext context;
    v1::GetJobResultsRequest request;
    request.set_job_id(kHuge);
    v1::GetJobResultsResponse response;
    ExpectShort(server.jobs().GetJobResults(&context, request, &response),
                grpc::StatusCode::NOT_FOUND, "GetJobResults");
  }
  {
    grpc::ClientContext context;
    v1::WatchJobRequest request;
    request.set_job_id(kHuge);
    auto reader = server.jobs().WatchJob(&context, request);
    v1::JobUpdate update;
    while (reader->Read(&update)) {
    }
    ExpectShort(reader->Finish(), grpc::StatusCode::NOT_FOUND, "WatchJob");
  }
}

TEST(BoundedErrorsTest, HugeNamesInRequestsAnswerInvalidArgumentWithShortMessages) {
  InProcessServer server;
  v1::SimulateRequest simulate;
  *simulate.mutable_scenario() = ScenarioMessage(0.01);
  simulate.mutable_history()->add_channels(kHuge);
  ExpectShort(ReadSimulate(server.sim(), simulate).status, grpc::StatusCode::INVALID_ARGUMENT,
              "history channel");

  for (const bool output : {true, false}) {
    v1::EvaluateRequest evaluate;
    *evaluate.add_scenarios() = ScenarioMessage(0.01);
    evaluate.mutable_sensitivity()->add_parameters(output ? "stiffness" : kHuge);
    evaluate.mutable_sensitivity()->add_outputs(output ? kHuge : "delta_phi1_percent");
    v1::EvaluateResponse response;
    grpc::ClientContext context;
    ExpectShort(server.sim().Evaluate(&context, evaluate, &response),
                grpc::StatusCode::INVALID_ARGUMENT, output ? "output" : "parameter");
  }
}

TEST(BoundedErrorsTest, ManyViolationsAreCappedInTheDetails) {
  InProcessServer server;
  v1::SimulateRequest simulate;
  *simulate.mutable_scenario() = ScenarioMessage(0.01);
  for (int i = 0; i < 1000; ++i) {
    simulate.mutable_history()->add_channels(std::string(1000, 'c') + std::to_string(i));
  }
  const grpc::Status status = ReadSimulate(server.sim(), simulate).status;
  ASSERT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
  EXPECT_NE(status.error_message().find("(and 999 more)"), std::string::npos)
      << status.error_message();
  google::rpc::Status details;
  ASSERT_TRUE(details.ParseFromString(status.error_details()));
  google::rpc::BadRequest bad_request;
  ASSERT_TRUE(details.details(0).UnpackTo(&bad_request));
  EXPECT_EQ(static_cast<size_t>(bad_request.field_violations_size()),
            service::kMaxReportedViolations);
}

TEST(BoundedErrorsTest, ListJobsRefusesAnUnknownState) {
  InProcessServer server;
  v1::ListJobsRequest request;
  request.set_state(static_cast<v1::JobState>(99));
  v1::ListJobsResponse response;
  grpc::ClientContext context;
  const grpc::Status status = server.jobs().ListJobs(&context, request, &response);
  ExpectBadRequest(status, "state");
  EXPECT_NE(status.error_message().find("99"), std::string::npos) << status.error_message();
  request.set_state(v1::JOB_STATE_RUNNING);
  grpc::ClientContext again;
  EXPECT_TRUE(server.jobs().ListJobs(&again, request, &response).ok());
}

bool MakeCertificate(const std::string& cert, const std::string& key) {
  const std::string command =
      "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost -keyout " + key +
      " -out " + cert + " > /dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

TEST(BoundedErrorsTest, TlsFileErrorsNameTheFile) {
  TempDir dir;
  const std::string cert = dir.File("cert.pem"), key = dir.File("key.pem");
  const std::string other_cert = dir.File("other-cert.pem"), other_key = dir.File("other-key.pem");
  if (!MakeCertificate(cert, key) || !MakeCertificate(other_cert, other_key)) {
    GTEST_SKIP() << "openssl could not make a certificate";
  }
  const std::string garbage = dir.File("garbage.pem");
  std::ofstream(garbage) << "not a certificate\n";
  const std::string db = dir.File("jobs.sqlite");
  struct Case {
    std::string cert, key, named;
  };
  for (const Case& c : {Case{garbage, key, garbage}, Case{cert, garbage, garbage},
                        Case{cert, other_key, other_key}}) {
    const ServerExit exit = RunServerToExit({"--db", db, "--tls-cert", c.cert, "--tls-key", c.key});
    EXPECT_NE(exit.code, 0) << exit.stderr_text;
    EXPECT_NE(exit.stderr_text.find(c.named), std::string::npos) << exit.stderr_text;
  }
}

}  // namespace
}  // namespace swingplate::testing
