# sphctl, the command-line client.
add_executable(sphctl sphctl/main.cpp sphctl/progress_display.cpp sphctl/completion.cpp)
target_link_libraries(sphctl PRIVATE sph::caselib sph::core sph::version CLI11::CLI11 nlohmann_json::nlohmann_json)
if(SPH_BUILD_SERVER)
  # The daemon's commands (submit, sweep, watch, list, show, cancel, fetch).
  target_sources(sphctl PRIVATE sphctl/remote_commands.cpp)
  target_link_libraries(sphctl PRIVATE sph::service_proto yaml-cpp)
  target_compile_definitions(sphctl PRIVATE SPH_HAVE_GRPC_CLIENT)
endif()
if(SPH_BUILD_SERVER)
  add_subdirectory(python)
endif()

# Installed files: the binary, its bash completion (made by the binary itself) and its man page
# (help2man, from --help and --version, where help2man is installed).
install(TARGETS sphctl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sphctl.bash
                   COMMAND sphctl completion bash > ${CMAKE_CURRENT_BINARY_DIR}/sphctl.bash DEPENDS sphctl)
set(sphctl_docs ${CMAKE_CURRENT_BINARY_DIR}/sphctl.bash)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sphctl.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME sphctl)
find_program(SPH_HELP2MAN help2man)
if(SPH_HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sphctl.1
                     COMMAND ${SPH_HELP2MAN} --no-info --name "run and manage SPH simulations"
                             --output ${CMAKE_CURRENT_BINARY_DIR}/sphctl.1 $<TARGET_FILE:sphctl>
                     DEPENDS sphctl)
  list(APPEND sphctl_docs ${CMAKE_CURRENT_BINARY_DIR}/sphctl.1)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sphctl.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
add_custom_target(sphctl_docs ALL DEPENDS ${sphctl_docs})
