#include "service/parse_failure_interceptor.h"

#include <optional>
#include <string>
#include <string_view>

#include "service/call_log.h"
#include "service/rpc_errors.h"

namespace swingplate::service {
namespace {

using grpc::experimental::InterceptionHookPoints;
using grpc::experimental::InterceptorBatchMethods;
using grpc::experimental::ServerRpcInfo;

// "/swingplate.v1.SimulationService/Evaluate" -> "Evaluate", as in the call log.
std::string_view ShortMethodName(std::string_view full) {
  const size_t slash = full.rfind('/');
  return slash == std::string_view::npos ? full : full.substr(slash + 1);
}

class ParseFailureInterceptor final : public grpc::experimental::Interceptor {
 public:
  explicit ParseFailureInterceptor(ServerRpcInfo* info) : info_(info) {}

  void Intercept(InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::POST_RECV_MESSAGE) &&
        methods->GetRecvMessage() == nullptr && HasOneRequest()) {
      // The clock starts here: the call record's duration is the failed call's.
      record_.emplace(ShortMethodName(info_->method()), 0);
    }
    if (record_ && methods->QueryInterceptionHookPoint(InterceptionHookPoints::PRE_SEND_STATUS)) {
      const grpc::Status status = InvalidArgument(
          "request", "the payload does not parse as the request message of " +
                         std::string(info_->method()) + " (protobuf binary expected)");
      methods->ModifySendStatus(status);
      record_->Done(status);
      record_.reset();
    }
    methods->Proceed();
  }

 private:
  bool HasOneRequest() const {
    return info_->type() == ServerRpcInfo::Type::UNARY ||
           info_->type() == ServerRpcInfo::Type::SERVER_STREAMING;
  }

  ServerRpcInfo* info_;
  std::optional<CallRecord> record_;
};

class Factory final : public grpc::experimental::ServerInterceptorFactoryInterface {
 public:
  grpc::experimental::Interceptor* CreateServerInterceptor(ServerRpcInfo* info) override {
    return new ParseFailureInterceptor(info);
  }
};

}  // namespace

std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>
MakeParseFailureInterceptorFactory() {
  return std::make_unique<Factory>();
}

}  // namespace swingplate::service
