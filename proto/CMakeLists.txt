# The wire contract, package sph.v1. Generated C++ in one library linked by caselib/, client/, server/.

# A library of .proto files' messages (no RPC stubs), linking `deps`.
function(sph_proto_library name)
  cmake_parse_arguments(P "" "" "PROTOS;DEPS" ${ARGN})
  add_library(${name} ${P_PROTOS})
  target_link_libraries(${name} PUBLIC protobuf::libprotobuf ${P_DEPS})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
  protobuf_generate(TARGET ${name} LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                    PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

sph_proto_library(sph_proto PROTOS sph/v1/field_rule.proto sph/v1/case.proto)
add_library(sph::proto ALIAS sph_proto)

# A library of one .proto with its gRPC stubs.
function(sph_grpc_proto_library name proto)
  sph_proto_library(${name} PROTOS ${proto} DEPS gRPC::grpc++ ${ARGN})
  protobuf_generate(TARGET ${name} LANGUAGE grpc GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
                    PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
                    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# The service API (sph.v1.Simulation), with its gRPC stubs: only where gRPC is built (sphd and
# the remote client; the GPU machine has no gRPC). And grpc.health.v1, the client side of the
# health service sphd serves.
if(SPH_BUILD_SERVER)
  sph_grpc_proto_library(sph_service_proto sph/v1/service.proto sph::proto)
  add_library(sph::service_proto ALIAS sph_service_proto)
  sph_grpc_proto_library(sph_health_proto grpc/health/v1/health.proto)
  add_library(sph::health_proto ALIAS sph_health_proto)
  # What sphd's cluster backend and its worker on a node hand each other (no RPC of its own).
  sph_proto_library(sph_worker_proto PROTOS sph/v1/worker.proto DEPS sph::service_proto)
  add_library(sph::worker_proto ALIAS sph_worker_proto)
  # google.rpc.Status and the error details sphd attaches to a refused call.
  sph_proto_library(sph_rpc_proto PROTOS google/rpc/status.proto google/rpc/error_details.proto)
  add_library(sph::rpc_proto ALIAS sph_rpc_proto)
endif()
