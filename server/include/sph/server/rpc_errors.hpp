#pragma once
// A refused call as gRPC clients expect it: the status code and message, and in the
// `grpc-status-details-bin` trailer a google.rpc.Status with one detail a client can read
// without parsing the message: BadRequest (every bad field and why) for INVALID_ARGUMENT,
// ErrorInfo (a reason such as QUEUE_FULL, domain "sph.v1") for every other code.
#include <grpcpp/grpcpp.h>

#include <string>
#include <utility>
#include <vector>

namespace sph::server {

// One bad field: its path and why (the message repeats it with the value).
using FieldViolation = std::pair<std::string, std::string>;

grpc::Status bad_request(const std::string& message, const std::vector<FieldViolation>& violations);
// INVALID_ARGUMENT about one field of the request, its message "field: why".
grpc::Status bad_field(const std::string& message);
grpc::Status refused(grpc::StatusCode code, const std::string& reason, const std::string& message);

}  // namespace sph::server
