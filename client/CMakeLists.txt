# sphctl, the command-line client.
add_executable(sphctl sphctl/main.cpp sphctl/progress_display.cpp)
target_link_libraries(sphctl PRIVATE sph::spec sph::core CLI11::CLI11 nlohmann_json::nlohmann_json)
if(SPH_BUILD_SERVER)
  # The daemon's commands (submit, sweep, watch, list, show, cancel, fetch).
  target_sources(sphctl PRIVATE sphctl/remote_commands.cpp)
  target_link_libraries(sphctl PRIVATE sph::service_proto yaml-cpp)
  target_compile_definitions(sphctl PRIVATE SPH_HAVE_GRPC_CLIENT)
endif()
if(SPH_BUILD_SERVER)
  add_subdirectory(python)
endif()
