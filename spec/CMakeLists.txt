# Case files (YAML/JSON → sph.v1.CaseSpec → validated → core's SimulationConfig). Shared by
# sphctl's local run and sphd, so a case is checked by the same rules wherever it is submitted.
add_library(sph_spec src/case_file.cpp src/yaml_check.cpp src/validate.cpp src/study.cpp src/regime_map.cpp src/field_label.cpp)
add_library(sph::spec ALIAS sph_spec)
target_include_directories(sph_spec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sph_spec PUBLIC sph::proto sph::core PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

# The JSON Schema of case files, made from case.proto's descriptor and its comments
# (spec/schema/generate.py). The committed spec/schema/case.schema.json is what editors and the
# docs point at; the test schema.up_to_date fails when it differs from this build's.
find_program(SPH_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(SPH_CASE_SCHEMA ${CMAKE_CURRENT_BINARY_DIR}/case.schema.json CACHE INTERNAL "The case schema this build made")
add_custom_command(
  OUTPUT ${SPH_CASE_SCHEMA}
  COMMAND protobuf::protoc -I ${PROJECT_SOURCE_DIR}/proto --include_source_info --include_imports
          --descriptor_set_out=${CMAKE_CURRENT_BINARY_DIR}/case.desc sph/v1/case.proto
  COMMAND ${SPH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema/generate.py ${CMAKE_CURRENT_BINARY_DIR}/case.desc
          ${SPH_CASE_SCHEMA}
  DEPENDS ${PROJECT_SOURCE_DIR}/proto/sph/v1/case.proto ${CMAKE_CURRENT_SOURCE_DIR}/schema/generate.py
  COMMENT "JSON Schema of case files")
add_custom_target(case_schema ALL DEPENDS ${SPH_CASE_SCHEMA})
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/schema/case.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/sph)
