#include "sph/server/rpc_errors.hpp"

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace sph::server {
namespace {

grpc::Status with_detail(grpc::StatusCode code, const std::string& message, const google::protobuf::Message& detail) {
  google::rpc::Status s;
  s.set_code(int(code));
  s.set_message(message);
  s.add_details()->PackFrom(detail);
  return grpc::Status(code, message, s.SerializeAsString());
}

}  // namespace

grpc::Status bad_request(const std::string& message, const std::vector<FieldViolation>& violations) {
  google::rpc::BadRequest b;
  for (const auto& [field, why] : violations) {
    auto* v = b.add_field_violations();
    v->set_field(field);
    v->set_description(why);
  }
  return with_detail(grpc::StatusCode::INVALID_ARGUMENT, message, b);
}

grpc::Status bad_field(const std::string& message) {
  const auto colon = message.find(": ");
  const std::string field = colon == std::string::npos ? "" : message.substr(0, colon);
  return bad_request(message, {{field, colon == std::string::npos ? message : message.substr(colon + 2)}});
}

grpc::Status refused(grpc::StatusCode code, const std::string& reason, const std::string& message) {
  google::rpc::ErrorInfo info;
  info.set_reason(reason);
  info.set_domain("sph.v1");
  return with_detail(code, message, info);
}

}  // namespace sph::server
