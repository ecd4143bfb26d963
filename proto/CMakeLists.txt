# The wire contract, package sph.v1. Generated C++ in one library linked by spec/, client/, server/.
add_library(sph_proto sph/v1/case.proto)
add_library(sph::proto ALIAS sph_proto)
target_link_libraries(sph_proto PUBLIC protobuf::libprotobuf)
target_include_directories(sph_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET sph_proto LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
