#pragma once
// Why the service refused a request, in terms of no transport: a code (gRPC's status codes by
// meaning, and the HTTP gateway's), a machine-readable reason (QUEUE_FULL, CASE_TOO_LARGE, ...;
// docs/api.md lists them), the message a person reads, and for a bad request every bad field.
// The gRPC adapter turns it into a status with google.rpc details (rpc_errors.hpp).
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sph::server {

enum class RefusalCode {
  kInvalidArgument,
  kNotFound,
  kResourceExhausted,
  kFailedPrecondition,
  kUnauthenticated,
  kUnavailable,
  kOutOfRange,
  kCancelled,
};

// One bad field: its path and why (the message repeats it with the value).
using FieldViolation = std::pair<std::string, std::string>;

struct Refusal {
  RefusalCode code = RefusalCode::kInvalidArgument;
  std::string reason;   // for every code but kInvalidArgument
  std::string message;
  std::vector<FieldViolation> violations;  // kInvalidArgument
};

// What a call of the service returns: nothing when it did what was asked.
using Refused = std::optional<Refusal>;

inline Refusal refuse(RefusalCode code, std::string reason, std::string message) {
  return {code, std::move(reason), std::move(message), {}};
}
inline Refusal bad_request(std::string message, std::vector<FieldViolation> violations) {
  return {RefusalCode::kInvalidArgument, "", std::move(message), std::move(violations)};
}
// A bad request about one field, its message "field: why".
inline Refusal bad_field(const std::string& message) {
  const auto colon = message.find(": ");
  const std::string field = colon == std::string::npos ? "" : message.substr(0, colon);
  return bad_request(message, {{field, colon == std::string::npos ? message : message.substr(colon + 2)}});
}

}  // namespace sph::server
