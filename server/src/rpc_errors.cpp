#include "sph/server/rpc_errors.hpp"

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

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

}  // namespace

grpc::Status to_status(const Refused& r) {
  if (!r) return grpc::Status::OK;
  google::rpc::Status s;
  s.set_code(int(grpc_code(r->code)));
  s.set_message(r->message);
  if (r->code == RefusalCode::kInvalidArgument) {
    google::rpc::BadRequest b;
    for (const auto& [field, why] : r->violations) {
      auto* v = b.add_field_violations();
      v->set_field(field);
      v->set_description(why);
    }
    s.add_details()->PackFrom(b);
  } else {
    google::rpc::ErrorInfo info;
    info.set_reason(r->reason);
    info.set_domain("sph.v1");
    s.add_details()->PackFrom(info);
  }
  return grpc::Status(grpc_code(r->code), r->message, s.SerializeAsString());
}

}  // namespace sph::server
