# The Python client, package `sph` (docs/python.md): its modules and the gRPC stubs generated from
# proto/ with Debian's protoc and grpc_python_plugin, laid out in ${CMAKE_BINARY_DIR}/python, the
# folder PYTHONPATH names. The health stubs go inside the package (sph/_health), so they never
# shadow grpcio's own `grpc` package.
find_program(SPH_GRPC_PYTHON_PLUGIN grpc_python_plugin)
if(NOT SPH_GRPC_PYTHON_PLUGIN)
  message(STATUS "sph: grpc_python_plugin not found (protobuf-compiler-grpc): no Python client")
  return()
endif()
set(SPH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "The Python client's folder (PYTHONPATH)")
set(pkg ${SPH_PYTHON_DIR}/sph)
set(proto ${PROJECT_SOURCE_DIR}/proto)
set(stubs ${pkg}/v1/field_rule_pb2.py ${pkg}/v1/case_pb2.py ${pkg}/v1/service_pb2.py ${pkg}/v1/service_pb2_grpc.py
          ${pkg}/_health/health_pb2.py ${pkg}/_health/health_pb2_grpc.py
          ${pkg}/_rpc/status_pb2.py ${pkg}/_rpc/error_details_pb2.py)
add_custom_command(
  OUTPUT ${stubs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${pkg}/v1 ${pkg}/_health ${pkg}/_rpc
  COMMAND protobuf::protoc -I ${proto} --python_out=${SPH_PYTHON_DIR} --grpc_python_out=${SPH_PYTHON_DIR}
          --plugin=protoc-gen-grpc_python=${SPH_GRPC_PYTHON_PLUGIN} sph/v1/field_rule.proto sph/v1/case.proto
          sph/v1/service.proto
  COMMAND protobuf::protoc -I ${proto}/grpc/health/v1 --python_out=${pkg}/_health --grpc_python_out=${pkg}/_health
          --plugin=protoc-gen-grpc_python=${SPH_GRPC_PYTHON_PLUGIN} health.proto
  # The plugin imports a root-level file as a top-level module; inside the package it is relative.
  COMMAND sed -i "s/^import health_pb2 as/from . import health_pb2 as/" ${pkg}/_health/health_pb2_grpc.py
  COMMAND protobuf::protoc -I ${proto}/google/rpc --python_out=${pkg}/_rpc status.proto error_details.proto
  COMMAND ${CMAKE_COMMAND} -E touch ${pkg}/v1/__init__.py ${pkg}/_health/__init__.py ${pkg}/_rpc/__init__.py
  DEPENDS ${proto}/sph/v1/field_rule.proto ${proto}/sph/v1/case.proto ${proto}/sph/v1/service.proto ${proto}/grpc/health/v1/health.proto
          ${proto}/google/rpc/status.proto ${proto}/google/rpc/error_details.proto
  COMMENT "Python stubs of sph.v1, grpc.health.v1 and google.rpc")
set(sources sph/__init__.py sph/client.py sph/frames.py sph/pictures.py)
set(copies)
foreach(f ${sources})
  add_custom_command(OUTPUT ${SPH_PYTHON_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${SPH_PYTHON_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND copies ${SPH_PYTHON_DIR}/${f})
endforeach()
add_custom_target(sph_python ALL DEPENDS ${stubs} ${copies})
# Where Debian's python3 finds packages of /usr (and /usr/local) without PYTHONPATH.
install(DIRECTORY ${pkg} DESTINATION lib/python3/dist-packages PATTERN __pycache__ EXCLUDE)
