# sphd, the gRPC simulation service: the job store (SQLite), the event streams, the scheduler and
# device manager, and the service itself, as a library (its tests link it) and the daemon.
find_package(SQLite3 REQUIRED)
find_package(spdlog REQUIRED)
add_library(sph_server
  src/access.cpp
  src/daemon_config.cpp
  src/job_store.cpp
  src/job_events.cpp
  src/case_admission.cpp
  src/job_runner.cpp
  src/scheduler.cpp
  src/simulation_service.cpp
)
add_library(sph::server ALIAS sph_server)
target_include_directories(sph_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sph_server PUBLIC sph::service_proto sph::spec sph::core SQLite::SQLite3 spdlog::spdlog
                      PRIVATE yaml-cpp)

add_executable(sphd src/main.cpp)
target_link_libraries(sphd PRIVATE sph::server gRPC::grpc++_reflection CLI11::CLI11)
