#include "sph/server/rpc_errors.hpp"

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

#include <algorithm>
#include <string>

namespace sph::server {
namespace {

grpc::StatusCode grpc_code(RefusalCode c) {
  switch (c) {
    case RefusalCode::kInvalidArgument: return grpc::StatusCode::INVALID_ARGUMENT;
    case RefusalCode::kNotFound: return grpc::StatusCode::NOT_FOUND;
    case RefusalCode::kResourceExhausted: return grpc::StatusCode::RESOURCE_EXHAUSTED;
    case RefusalCode::kFailedPrecondition: return grpc::StatusCode::FAILED_PRECONDITION;
    case RefusalCode::kUnauthenticated: return grpc::StatusCode::UNAUTHENTICATED;
    case RefusalCode::kUnavailable: return grpc::StatusCode::UNAVAILABLE;
    case RefusalCode::kOutOfRange: return grpc::StatusCode::OUT_OF_RANGE;
    case RefusalCode::kCancelled: return grpc::StatusCode::CANCELLED;
  }
  return grpc::StatusCode::UNKNOWN;
}

// A status travels in the reply's trailing metadata, which clients take up to 8 KiB of (gRPC's
// default): a case with hundreds of errors (every wall thinner than a huge particle_spacing) would
// otherwise reach the client as "metadata size exceeds limit" instead of its errors. The message
// and the violations each keep what fits in a share of that, then say how many more there are.
constexpr std::size_t kMessageBytes = 1200, kViolationBytes = 1500;  // percent-encoded, base64: under 6 KiB

std::string clamped_message(const std::string& m) {
  if (m.size() <= kMessageBytes) return m;
  std::size_t cut = m.rfind('\n', kMessageBytes);
  if (cut == std::string::npos) cut = kMessageBytes;
  std::size_t more = 0;
  for (std::size_t i = cut; i < m.size(); ++i) more += m[i] == '\n';
  return m.substr(0, cut) + "\n  ... and " + std::to_string(std::max<std::size_t>(more, 1)) + " more";
}

}  // namespace

grpc::Status to_status(const Refused& r) {
  if (!r) return grpc::Status::OK;
  google::rpc::Status s;
  s.set_code(int(grpc_code(r->code)));
  const std::string message = clamped_message(r->message);
  s.set_message(message);
  if (r->code == RefusalCode::kInvalidArgument) {
    google::rpc::BadRequest b;
    std::size_t bytes = 0, kept = 0;
    for (const auto& [field, why] : r->violations) {
      if (bytes + field.size() + why.size() > kViolationBytes) break;
      bytes += field.size() + why.size();
      ++kept;
      auto* v = b.add_field_violations();
      v->set_field(field);
      v->set_description(why);
    }
    if (kept < r->violations.size()) {
      auto* v = b.add_field_violations();
      v->set_field("");
      v->set_description("... and " + std::to_string(r->violations.size() - kept) + " more errors");
    }
    s.add_details()->PackFrom(b);
  } else {
    google::rpc::ErrorInfo info;
    info.set_reason(r->reason);
    info.set_domain("sph.v1");
    s.add_details()->PackFrom(info);
  }
  return grpc::Status(grpc_code(r->code), message, s.SerializeAsString());
}

}  // namespace sph::server
