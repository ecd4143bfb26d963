# Case files (YAML/JSON → sph.v1.CaseSpec → validated → core's SimulationConfig). Shared by
# sphctl's local run and sphd, so a case is checked by the same rules wherever it is submitted.
add_library(sph_spec src/case_file.cpp src/yaml_check.cpp src/validate.cpp src/study.cpp src/regime_map.cpp)
add_library(sph::spec ALIAS sph_spec)
target_include_directories(sph_spec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sph_spec PUBLIC sph::proto sph::core PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
