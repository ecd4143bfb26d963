find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of core/: one executable, one test per case (ctest label `unit`).
add_executable(sph_unit_tests
  unit/kernels_test.cpp
  unit/eos_test.cpp
  unit/pair_terms_test.cpp
  unit/cell_list_test.cpp
  unit/engine_test.cpp
  unit/precision_test.cpp
  unit/two_phase_terms_test.cpp
  unit/flow_regime_test.cpp
  unit/open_boundary_test.cpp
  unit/time_step_test.cpp
)
target_link_libraries(sph_unit_tests PRIVATE sph::core GTest::gtest_main)
# Unit tests are small: one thread each, so `ctest -j2` runs two at once without oversubscribing.
gtest_discover_tests(sph_unit_tests PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)

if(SPH_BUILD_SPEC)
  # The case format, and sphctl as a user runs it.
  add_executable(sph_case_file_tests unit/case_file_test.cpp unit/field_rules_test.cpp unit/field_label_test.cpp
                 unit/expressions_test.cpp)
  target_link_libraries(sph_case_file_tests PRIVATE sph::caselib GTest::gtest_main)
  target_compile_definitions(sph_case_file_tests PRIVATE SPH_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
                             SPH_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(sph_case_file_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  add_test(NAME sphctl.local_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sphctl_local_run.sh
           $<TARGET_FILE:sphctl> ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/sphctl_run)
  set_tests_properties(sphctl.local_run PROPERTIES LABELS integration ENVIRONMENT OMP_NUM_THREADS=1)
  add_test(NAME examples.run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/examples_run.sh $<TARGET_FILE:sphctl>
           ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/examples_run)
  set_tests_properties(examples.run PROPERTIES LABELS integration ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  add_subdirectory(validation)
  # sphctl's own pieces that need no daemon.
  add_executable(sph_cli_unit_tests unit/progress_line_test.cpp ${PROJECT_SOURCE_DIR}/client/sphctl/progress_display.cpp)
  target_include_directories(sph_cli_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/client/sphctl)
  target_link_libraries(sph_cli_unit_tests PRIVATE sph::core GTest::gtest_main)
  gtest_discover_tests(sph_cli_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  # The API keeps to buf's STANDARD lint rules (proto/buf.yaml); buf comes from tools/ (npm).
  add_test(NAME proto.buf_lint COMMAND ${PROJECT_SOURCE_DIR}/tools/node_modules/.bin/buf lint
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/proto)
  set_tests_properties(proto.buf_lint PROPERTIES LABELS unit)
  # The committed copies of what case.proto declares are this build's (regenerate them with
  # tools/update_generated.sh), and every shipped case validates against the schema.
  foreach(pair "case.schema.json=caselib/schema/case.schema.json" "case_defaults.hpp=core/include/sph/model/case_defaults.hpp"
          "case-fields.md=docs/case-fields.md")
    string(REPLACE "=" ";" pair "${pair}")
    list(GET pair 0 built)
    list(GET pair 1 committed)
    add_test(NAME generated.up_to_date.${built} COMMAND ${CMAKE_COMMAND} -E compare_files ${SPH_GENERATED_DIR}/${built}
             ${PROJECT_SOURCE_DIR}/${committed})
    set_tests_properties(generated.up_to_date.${built} PROPERTIES LABELS unit)
  endforeach()
  file(GLOB shipped_cases ${PROJECT_SOURCE_DIR}/cases/*.yaml ${PROJECT_SOURCE_DIR}/cases/*/*.yaml)
  add_test(NAME schema.shipped_cases COMMAND ${SPH_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/caselib/schema/check_cases.py
           ${PROJECT_SOURCE_DIR}/caselib/schema/case.schema.json ${shipped_cases})
  set_tests_properties(schema.shipped_cases PROPERTIES LABELS unit)
endif()
if(SPH_BUILD_SPEC AND SPH_BUILD_SERVER)
  # sphd as a client meets it: each test starts a real daemon on 127.0.0.1 (integration/).
  # The daemon's parts on their own: the job store and the event log.
  add_executable(sph_server_unit_tests unit/job_store_test.cpp unit/job_events_test.cpp unit/job_service_test.cpp
                 unit/frame_encoding_test.cpp unit/slurm_cli_test.cpp unit/worker_files_test.cpp
                 unit/daemon_config_test.cpp)
  target_link_libraries(sph_server_unit_tests PRIVATE sph::server GTest::gtest_main)
  target_compile_definitions(sph_server_unit_tests PRIVATE SPH_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
  gtest_discover_tests(sph_server_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

  add_executable(sph_sphd_tests integration/sphd_test.cpp)
  target_link_libraries(sph_sphd_tests PRIVATE sph::service_proto sph::health_proto sph::caselib GTest::gtest_main)
  target_compile_definitions(sph_sphd_tests PRIVATE SPHD_PATH="$<TARGET_FILE:sphd>"
                             SPH_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
                             SPH_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/sphd_work")
  add_dependencies(sph_sphd_tests sphd)
  # Each test's daemon runs its jobs on one thread; two tests at a time fill the 2-core CI box.
  gtest_discover_tests(sph_sphd_tests PROPERTIES LABELS integration TIMEOUT 600 DISCOVERY_TIMEOUT 60)

  # Hostile and careless requests, named clients, and the windows a kill -9 leaves.
  add_executable(sph_sphd_hostile_tests integration/sphd_hostile_test.cpp)
  target_link_libraries(sph_sphd_hostile_tests PRIVATE sph::service_proto sph::rpc_proto sph::caselib GTest::gtest_main)
  target_compile_definitions(sph_sphd_hostile_tests PRIVATE SPHD_PATH="$<TARGET_FILE:sphd>"
                             SPHCTL_PATH="$<TARGET_FILE:sphctl>" SPH_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
                             SPH_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/sphd_work")
  add_dependencies(sph_sphd_hostile_tests sphd sphctl)
  gtest_discover_tests(sph_sphd_hostile_tests PROPERTIES LABELS integration TIMEOUT 600 DISCOVERY_TIMEOUT 60)

  add_test(NAME install.layout COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/install_layout.sh ${CMAKE_BINARY_DIR}
           ${CMAKE_CURRENT_BINARY_DIR}/install_layout)
  set_tests_properties(install.layout PROPERTIES LABELS integration)

  # The HTTP gateway against a real daemon, through cpp-httplib's client.
  add_executable(sph_http_gateway_tests integration/http_gateway_test.cpp)
  target_link_libraries(sph_http_gateway_tests PRIVATE sph::service_proto sph::caselib PkgConfig::CPP_HTTPLIB
                        nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(sph_http_gateway_tests PRIVATE SPHD_PATH="$<TARGET_FILE:sphd>"
                             SPH_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
                             SPH_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/sphd_work")
  add_dependencies(sph_http_gateway_tests sphd)
  gtest_discover_tests(sph_http_gateway_tests PROPERTIES LABELS integration TIMEOUT 600 DISCOVERY_TIMEOUT 60)

  # The Python client against a real daemon, with Debian's python3 (its grpcio, protobuf, h5py).
  if(TARGET sph_python)
    find_program(SPH_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
    add_test(NAME python.client COMMAND ${SPH_SYSTEM_PYTHON} -m unittest -v test_client
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.client PROPERTIES LABELS integration TIMEOUT 300
                         ENVIRONMENT "PYTHONPATH=${SPH_PYTHON_DIR};SPHD=$<TARGET_FILE:sphd>;SPH_CASES_DIR=${PROJECT_SOURCE_DIR}/cases;PYTHONDONTWRITEBYTECODE=1")
    add_test(NAME python.pictures COMMAND ${SPH_SYSTEM_PYTHON} -m unittest -v test_pictures
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.pictures PROPERTIES LABELS unit TIMEOUT 60
                         ENVIRONMENT "PYTHONPATH=${SPH_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
  endif()
  add_test(NAME sphctl.remote COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sphctl_remote.sh
           $<TARGET_FILE:sphctl> $<TARGET_FILE:sphd> ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/sphctl_remote)
  set_tests_properties(sphctl.remote PROPERTIES LABELS integration TIMEOUT 600)

  # sphd's Slurm backend against a real slurmctld and slurmd that the test starts on this host
  # (skipped, with the reason, where slurm-wlm cannot start).
  add_test(NAME slurm.backend COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_backend.sh
           $<TARGET_FILE:sphctl> $<TARGET_FILE:sphd> ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/slurm_backend)
  set_tests_properties(slurm.backend PROPERTIES LABELS "integration;slurm" TIMEOUT 900 SKIP_RETURN_CODE 77
                       RUN_SERIAL TRUE)

  # The container image, built with podman on a Debian root filesystem from mmdebstrap, run as a
  # user would (skipped, with the reason, where podman cannot run a container).
  add_test(NAME deploy.container COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy/container_smoke.sh ${CMAKE_BINARY_DIR}
           $<TARGET_FILE:sphctl> ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/container_smoke)
  set_tests_properties(deploy.container PROPERTIES LABELS "integration;container" TIMEOUT 900 SKIP_RETURN_CODE 77
                       RUN_SERIAL TRUE)

  # The dashboard in headless Chromium (Debian's, driven by web/'s playwright-core) against a
  # real sphd; screenshots in browser/. Fails, saying why, where Chromium or web/node_modules
  # is missing (deploy/install-deps installs both).
  find_program(SPH_NODE_FOR_TESTS node)
  add_test(NAME browser.dashboard COMMAND ${SPH_NODE_FOR_TESTS} --test --test-concurrency=1 --test-reporter=spec
           ${CMAKE_CURRENT_SOURCE_DIR}/browser/dashboard.test.mjs)
  set_tests_properties(browser.dashboard PROPERTIES LABELS "integration;browser" TIMEOUT 900
                       ENVIRONMENT "SPHD=$<TARGET_FILE:sphd>;SPH_BROWSER_OUT=${CMAKE_CURRENT_BINARY_DIR}/browser")
endif()
# The layers of docs/architecture.md: an include pointing up or across them (core's physics <
# model < engine, scene, io, analysis < driver; spec, server and client above core) fails.
find_program(SPH_PYTHON_FOR_LINT python3 PATHS /usr/bin)
add_test(NAME lint.layers COMMAND ${SPH_PYTHON_FOR_LINT} ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(lint.layers PROPERTIES LABELS unit)
# The systemd unit's hardening, as systemd itself rates it (offline: no running systemd needed);
# above 3.0 ("OK") fails.
find_program(SPH_SYSTEMD_ANALYZE systemd-analyze)
add_test(NAME deploy.systemd_security
         COMMAND ${SPH_SYSTEMD_ANALYZE} security --offline=true --threshold=30 ${PROJECT_SOURCE_DIR}/deploy/sphd.service)
set_tests_properties(deploy.systemd_security PROPERTIES LABELS unit)
# The Kubernetes manifests against the API's schemas (tools/: kubernetes-models), and the check
# itself against a manifest it must refuse.
find_program(SPH_NODE_FOR_DEPLOY node)
file(GLOB SPH_K8S_MANIFESTS ${PROJECT_SOURCE_DIR}/deploy/kubernetes/*.yaml)
add_test(NAME deploy.kubernetes_manifests COMMAND ${SPH_NODE_FOR_DEPLOY} ${PROJECT_SOURCE_DIR}/tools/check_kubernetes.mjs ${SPH_K8S_MANIFESTS})
add_test(NAME deploy.kubernetes_check_refuses COMMAND ${SPH_NODE_FOR_DEPLOY} ${PROJECT_SOURCE_DIR}/tools/check_kubernetes.mjs
         ${CMAKE_CURRENT_SOURCE_DIR}/deploy/bad_statefulset.yaml)
set_tests_properties(deploy.kubernetes_manifests deploy.kubernetes_check_refuses PROPERTIES LABELS unit)
if(TARGET sphd)
  add_test(NAME deploy.kubernetes_settings COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy/kubernetes_settings.sh
           $<TARGET_FILE:sphd> ${SPH_NODE_FOR_DEPLOY} ${CMAKE_CURRENT_BINARY_DIR}/kubernetes_settings)
  set_tests_properties(deploy.kubernetes_settings PROPERTIES LABELS integration TIMEOUT 60)
  # A SIGTERM the moment sphd serves, on a loaded core, thirty times: each stops (a stop that
  # missed waits for ever; the test allows 60 s a stop, and each start as long as it takes).
  add_test(NAME sphd.stops_during_start COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sphd_stops_during_start.sh
           $<TARGET_FILE:sphd> ${CMAKE_CURRENT_BINARY_DIR}/sphd_stops_during_start)
  set_tests_properties(sphd.stops_during_start PROPERTIES LABELS integration TIMEOUT 900)
  # A second daemon on a port the first serves (gRPC, then HTTP) refuses to start, naming it.
  add_test(NAME sphd.port_taken COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sphd_port_taken.sh
           $<TARGET_FILE:sphd> ${CMAKE_CURRENT_BINARY_DIR}/sphd_port_taken)
  set_tests_properties(sphd.port_taken PROPERTIES LABELS integration TIMEOUT 180)
endif()
set_tests_properties(deploy.kubernetes_check_refuses PROPERTIES PASS_REGULAR_EXPRESSION "spec/replicas must be integer.*containerPort must be integer")
if(SPH_HAVE_CUDA)
  add_subdirectory(gpu)
endif()
