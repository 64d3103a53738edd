// Call guards: no exception crosses the gRPC boundary or a pool thread (an
// exception escaping a worker thread aborts the server; one escaping a
// handler makes gRPC answer UNIMPLEMENTED with an empty message). Every
// handler, worker task and control task runs its work through Guard(), which
// turns an exception into the status the call ends with:
//   std::bad_alloc (and bad_array_new_length) -> RESOURCE_EXHAUSTED
//   anything else                             -> INTERNAL
// both with a message naming `where`, and logs it at level error. The call's
// own record (call_log.h) then logs the status like any other.
//
// Thread safety: stateless functions.
#pragma once

#include <grpcpp/grpcpp.h>

#include <string_view>
#include <type_traits>
#include <utility>

#include "service/call_log.h"

namespace swingplate::service {

// The status for the exception being handled (call only inside a catch
// block). Never throws: under memory exhaustion it falls back to a short
// message that needs no allocation.
grpc::Status StatusFromCurrentException(std::string_view where) noexcept;

// Runs `body` (returning grpc::Status, or void for OK) and returns its status,
// or the status of the exception it threw.
template <typename Body>
grpc::Status Guard(std::string_view where, Body&& body) noexcept {
  try {
    if constexpr (std::is_void_v<std::invoke_result_t<Body&>>) {
      body();
      return grpc::Status::OK;
    } else {
      return body();
    }
  } catch (...) {
    return StatusFromCurrentException(where);
  }
}

// For unary handlers that finish before they return: runs `body` (returning
// grpc::Status) under Guard, finishes the call's default reactor with the
// status and logs the call record of `method`.
template <typename Body>
grpc::ServerUnaryReactor* FinishUnary(grpc::CallbackServerContext* context, std::string_view method,
                                      Body&& body) {
  CallRecord record(method, 0);
  const grpc::Status status = Guard(method, std::forward<Body>(body));
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(status);
  record.Done(status);
  return reactor;
}

// A server stream that ends at once with `status` (a stream handler whose
// reactor could not be made); it deletes itself when gRPC is done with it.
template <typename Response>
grpc::ServerWriteReactor<Response>* FailedStream(grpc::Status status) {
  class Failed final : public grpc::ServerWriteReactor<Response> {
   public:
    explicit Failed(grpc::Status s) { this->Finish(std::move(s)); }
    void OnDone() override { delete this; }
  };
  return new Failed(std::move(status));
}

// A server stream refused before it started (by authentication, or when
// `start` threw): logs the call record of `method` and ends it with `status`.
template <typename Response>
grpc::ServerWriteReactor<Response>* RefusedStream(std::string_view method, grpc::Status status) {
  CallRecord(method, 0).Done(status);
  return FailedStream<Response>(std::move(status));
}

// For handlers that hand their call to a reactor of their own: returns the
// reactor `start` made, or, when `start` threw before it had one, a reactor
// that ends the call with the exception's status (and logs the call record).
// Past that point the reactor's own code guards its work.
template <typename Start>
grpc::ServerUnaryReactor* GuardUnaryStart(grpc::CallbackServerContext* context,
                                          std::string_view method, Start&& start) {
  grpc::ServerUnaryReactor* reactor = nullptr;
  const grpc::Status status = Guard(method, [&] { reactor = start(); });
  if (reactor != nullptr) return reactor;
  return FinishUnary(context, method, [&] { return status; });
}

template <typename Response, typename Start>
grpc::ServerWriteReactor<Response>* GuardStreamStart(std::string_view method, Start&& start) {
  grpc::ServerWriteReactor<Response>* reactor = nullptr;
  const grpc::Status status = Guard(method, [&] { reactor = start(); });
  if (reactor != nullptr) return reactor;
  return RefusedStream<Response>(method, status);
}

}  // namespace swingplate::service
