# The wire contract, package sph.v1. Generated C++ in one library linked by spec/, client/, server/.
add_library(sph_proto sph/v1/case.proto)
add_library(sph::proto ALIAS sph_proto)
target_link_libraries(sph_proto PUBLIC protobuf::libprotobuf)
target_include_directories(sph_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET sph_proto LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})

# The service API (sph.v1.Simulation), with its gRPC stubs: only where gRPC is built (sphd and
# the remote client; the GPU machine has no gRPC).
if(SPH_BUILD_SERVER)
  add_library(sph_service_proto sph/v1/service.proto)
  add_library(sph::service_proto ALIAS sph_service_proto)
  target_link_libraries(sph_service_proto PUBLIC sph::proto gRPC::grpc++)
  target_include_directories(sph_service_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
  protobuf_generate(TARGET sph_service_proto LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                    PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
  protobuf_generate(TARGET sph_service_proto LANGUAGE grpc GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
                    PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
                    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})

  # grpc.health.v1, the client side of the health service sphd serves.
  add_library(sph_health_proto grpc/health/v1/health.proto)
  add_library(sph::health_proto ALIAS sph_health_proto)
  target_link_libraries(sph_health_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
  target_include_directories(sph_health_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
  protobuf_generate(TARGET sph_health_proto LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                    PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
  protobuf_generate(TARGET sph_health_proto LANGUAGE grpc GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
                    PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
                    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
endif()
