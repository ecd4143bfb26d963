# sphd, the gRPC simulation service: the job store (SQLite), the event streams, the scheduler and
# device manager, and the service itself, as a library (its tests link it) and the daemon.
find_package(SQLite3 REQUIRED)
find_package(spdlog REQUIRED)
add_library(sph_server
  src/access.cpp
  src/daemon_config.cpp
  src/job_store.cpp
  src/job_events.cpp
  src/job_runner.cpp
  src/job_backend.cpp
  src/scheduler.cpp
  src/job_service.cpp
  src/simulation_service.cpp
  src/rpc_errors.cpp
  src/http_gateway.cpp
  src/listen_address.cpp
  src/frame_encoding.cpp
  src/subprocess.cpp
  src/slurm_cli.cpp
  src/slurm_backend.cpp
  src/worker_files.cpp
  src/worker.cpp
)
add_library(sph::server ALIAS sph_server)
target_include_directories(sph_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sph_server PUBLIC sph::service_proto sph::worker_proto sph::rpc_proto sph::caselib sph::core SQLite::SQLite3 spdlog::spdlog
                      PRIVATE yaml-cpp PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json)

add_executable(sphd src/main.cpp)
target_link_libraries(sphd PRIVATE sph::server sph::version gRPC::grpc++_reflection CLI11::CLI11)
# Where sphd finds the dashboard when it runs from this build tree (installed: PREFIX/share/sph/web).
target_compile_definitions(sphd PRIVATE SPH_WEB_BUILD_DIR="${SPH_WEB_DIST}")
if(SPH_HAVE_DASHBOARD)
  add_dependencies(sphd sph_dashboard)
endif()

# Installed files: the daemon, its man page (help2man, where installed), the systemd unit and the
# settings file as an example.
install(TARGETS sphd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/deploy/sphd.service DESTINATION lib/systemd/system)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/sphd.yaml DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
find_program(SPH_HELP2MAN help2man)
if(SPH_HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sphd.8
                     COMMAND ${SPH_HELP2MAN} --no-info --section 8 --name "the SPH simulation daemon"
                             --output ${CMAKE_CURRENT_BINARY_DIR}/sphd.8 $<TARGET_FILE:sphd>
                     DEPENDS sphd)
  add_custom_target(sphd_man ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/sphd.8)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sphd.8 DESTINATION ${CMAKE_INSTALL_MANDIR}/man8)
endif()
