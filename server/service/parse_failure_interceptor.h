// ParseFailureInterceptor: a request payload that does not parse as the
// method's request message answers INVALID_ARGUMENT with a message, and the
// call appears in the call log.
//
// Why an interceptor: gRPC 1.51's callback handlers deserialize the request
// before any handler code runs, and on failure finish the call themselves
// with UNIMPLEMENTED and an empty message (server_callback_handlers.h: the
// handler's Deserialize and RunHandler are final). The only place left to see
// the failure is the interception point after the message was received
// (POST_RECV_MESSAGE: the received message is null when it did not parse),
// and the only way to correct the answer is the point before the status is
// sent (PRE_SEND_STATUS), where the status may be replaced.
//
// It applies to unary and server-streaming methods (one request message);
// in streaming-request methods (reflection) a bad message ends the reads.
//
// Thread safety: gRPC creates one interceptor per call and runs its hooks
// one batch at a time.
#pragma once

#include <grpcpp/support/server_interceptor.h>

#include <memory>

namespace swingplate::service {

std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>
MakeParseFailureInterceptorFactory();

}  // namespace swingplate::service
