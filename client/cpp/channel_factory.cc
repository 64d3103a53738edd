#include "channel_factory.h"

#include <grpcpp/support/client_interceptor.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <limits>
#include <sstream>

#include "text/pem.h"

namespace swingplate::cli {
namespace {

// The file's text, when it holds a PEM block whose label ends with `label`
// (gRPC would otherwise report a bad file only as a channel that never connects).
CliResult<std::string> ReadPem(const std::string& path, const char* what, const char* label) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InputError(std::string("cannot read the ") + what + " file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (!HasPemBlock(text.str(), label)) {
    return InputError(std::string("the ") + what + " file '" + path + "' holds no PEM " + label);
  }
  return text.str();
}

// Every unary method of the API and of grpc.health.v1 (streams are resumed by
// the commands themselves, with resume_from_sample / from_index).
constexpr const char* kUnaryMethods[][2] = {
    {"swingplate.v1.SimulationService", "Evaluate"},
    {"swingplate.v1.SimulationService", "GetModelInfo"},
    {"swingplate.v1.JobService", "SubmitJob"},
    {"swingplate.v1.JobService", "GetJob"},
    {"swingplate.v1.JobService", "CancelJob"},
    {"swingplate.v1.JobService", "ListJobs"},
    {"swingplate.v1.JobService", "GetJobResults"},
    {"grpc.health.v1.Health", "Check"},
};

// Adds `authorization: Bearer TOKEN` to the initial metadata of every call
// (see bearer_token.h for why metadata and not call credentials).
class BearerInterceptor final : public grpc::experimental::Interceptor {
 public:
  explicit BearerInterceptor(std::string header) : header_(std::move(header)) {}
  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(
            grpc::experimental::InterceptionHookPoints::PRE_SEND_INITIAL_METADATA)) {
      methods->GetSendInitialMetadata()->emplace("authorization", header_);
    }
    methods->Proceed();
  }

 private:
  const std::string header_;
};

class BearerInterceptorFactory final
    : public grpc::experimental::ClientInterceptorFactoryInterface {
 public:
  explicit BearerInterceptorFactory(const std::string& token) : header_("Bearer " + token) {}
  grpc::experimental::Interceptor* CreateClientInterceptor(
      grpc::experimental::ClientRpcInfo* /*info*/) override {
    return new BearerInterceptor(header_);
  }

 private:
  const std::string header_;
};

}  // namespace

std::string ServiceConfigJson(const ConnectionOptions& options) {
  std::ostringstream json;
  json << R"({"loadBalancingConfig":[{")" << options.load_balancing << R"(":{}}])";
  const int attempts = std::clamp(options.max_attempts, 1, 5);
  if (attempts > 1) {
    json << R"(,"methodConfig":[{"name":[)";
    bool first = true;
    for (const auto& method : kUnaryMethods) {
      json << (first ? "" : ",") << R"({"service":")" << method[0] << R"(","method":")" << method[1]
           << R"("})";
      first = false;
    }
    json << R"(],"retryPolicy":{"maxAttempts":)" << attempts
         << R"(,"initialBackoff":"0.2s","maxBackoff":"2s","backoffMultiplier":2,)"
         << R"("retryableStatusCodes":["UNAVAILABLE"]}}])";
  }
  json << "}";
  return json.str();
}

CliResult<std::shared_ptr<grpc::Channel>> CreateChannel(const ConnectionOptions& options) {
  if (options.target.empty()) return UsageError("--target must not be empty");
  if (options.load_balancing != "round_robin" && options.load_balancing != "pick_first") {
    return UsageError("--lb must be round_robin or pick_first, not '" + options.load_balancing +
                      "'");
  }
  grpc::ChannelArguments args;
  args.SetServiceConfigJSON(ServiceConfigJson(options));
  // Sweep points may carry histories; the server enforces its own message limit.
  args.SetMaxReceiveMessageSize(std::numeric_limits<int>::max());
  std::shared_ptr<grpc::ChannelCredentials> credentials;
  const bool tls = options.tls || !options.ca_cert_file.empty() || !options.cert_file.empty();
  if (tls) {
    grpc::SslCredentialsOptions ssl;
    if (!options.ca_cert_file.empty()) {
      auto roots = ReadPem(options.ca_cert_file, "CA certificate", "CERTIFICATE");
      if (!roots.ok()) return roots.error();
      ssl.pem_root_certs = *roots;
    }
    if (options.cert_file.empty() != options.key_file.empty()) {
      return UsageError("--cert and --key must be given together");
    }
    if (!options.cert_file.empty()) {
      auto cert = ReadPem(options.cert_file, "client certificate", "CERTIFICATE");
      if (!cert.ok()) return cert.error();
      auto key = ReadPem(options.key_file, "client key", "PRIVATE KEY");
      if (!key.ok()) return key.error();
      ssl.pem_cert_chain = *cert;
      ssl.pem_private_key = *key;
    }
    if (!options.tls_server_name.empty()) {
      args.SetSslTargetNameOverride(options.tls_server_name);
    }
    credentials = grpc::SslCredentials(ssl);
  } else {
    credentials = grpc::InsecureChannelCredentials();
  }
  if (options.token.empty()) return grpc::CreateCustomChannel(options.target, credentials, args);
  std::vector<std::unique_ptr<grpc::experimental::ClientInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(std::make_unique<BearerInterceptorFactory>(options.token));
  return grpc::experimental::CreateCustomChannelWithInterceptors(options.target, credentials, args,
                                                                 std::move(interceptors));
}

bool WaitForServer(grpc::Channel& channel, double seconds) {
  return channel.WaitForConnected(
      std::chrono::system_clock::now() +
      std::chrono::milliseconds(static_cast<long long>(std::max(seconds, 0.0) * 1e3)));
}

void ApplyDeadline(grpc::ClientContext* context, const ConnectionOptions& options,
                   double default_s) {
  const double seconds = options.timeout_s > 0 ? options.timeout_s : default_s;
  if (seconds <= 0) return;
  context->set_deadline(std::chrono::system_clock::now() +
                        std::chrono::microseconds(static_cast<long long>(seconds * 1e6)));
}

}  // namespace swingplate::cli
