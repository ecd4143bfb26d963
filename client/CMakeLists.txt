# sphctl, the command-line client.
add_executable(sphctl sphctl/main.cpp sphctl/progress_display.cpp)
target_link_libraries(sphctl PRIVATE sph::spec sph::core CLI11::CLI11 nlohmann_json::nlohmann_json)
