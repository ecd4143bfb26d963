#pragma once
// A refusal as gRPC clients expect it: the status code and message, and in the
// `grpc-status-details-bin` trailer a google.rpc.Status with one detail a client can read
// without parsing the message: BadRequest (every bad field and why) for INVALID_ARGUMENT,
// ErrorInfo (the reason, domain "sph.v1") for every other code.
#include <grpcpp/grpcpp.h>

#include "sph/server/refusal.hpp"

namespace sph::server {

grpc::Status to_status(const Refused& r);

}  // namespace sph::server
