find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(unit_tests
  unit/test_chain_eom.cpp unit/test_sin_cos.cpp
  unit/test_support.cpp unit/test_coupled_split.cpp unit/test_support_validation.cpp unit/test_landing.cpp
  unit/test_periodic_lowpass.cpp unit/test_vertical_force_deconvolution.cpp
  unit/test_winter_validation.cpp
  unit/test_request_mapping.cpp
  unit/test_pipeline.cpp
  unit/test_data_regeneration.cpp
  unit/test_moment_fit.cpp unit/test_root_loads.cpp unit/test_fit_start.cpp
  unit/test_fit_whitened_search.cpp
  unit/test_fit_measured_grf.cpp unit/test_fit_ga_plates.cpp
  unit/test_fit_pipeline.cpp unit/test_cmaes_module.cpp
  unit/test_stiffness.cpp unit/test_moment_uncertainty.cpp unit/test_grf_plausibility.cpp unit/test_mass_from_plates.cpp
  unit/test_gait_events.cpp unit/test_walk_criteria.cpp
  unit/test_format_registry.cpp
  unit/test_kinematics_text.cpp unit/test_grf_text.cpp unit/test_plate_sign.cpp unit/test_opensim_convention.cpp unit/test_opensim_subject.cpp unit/test_opensim_rajagopal_walk.cpp unit/test_plate_grf.cpp unit/test_plate_filtering.cpp unit/test_subject_lengths.cpp unit/test_result_export.cpp unit/test_report.cpp unit/test_marker_kinematics.cpp
  unit/test_c3d.cpp unit/test_c3d_variants.cpp unit/test_c3d_plate_zero.cpp unit/test_clinical_c3d.cpp unit/test_trc_clinical.cpp unit/test_marker_names.cpp
  unit/test_left_stride.cpp
  unit/test_robustness.cpp
  unit/test_segment_stretch.cpp
  unit/test_stride_window.cpp
  unit/test_stretching_chain.cpp
  unit/test_stride_edges.cpp unit/test_corpus.cpp unit/test_kinematics_only_defaults.cpp
  unit/test_derive_c3d_leg_flags.cpp)
target_link_libraries(unit_tests PRIVATE og_api GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE ORTHOGAIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# The service's own logic without a socket: the cgroup CPU quota, the job store's URL.
add_executable(server_unit_tests unit/test_cpu_quota.cpp unit/test_redis_url.cpp unit/test_router.cpp)
target_link_libraries(server_unit_tests PRIVATE og_server GTest::gtest_main)
gtest_discover_tests(server_unit_tests DISCOVERY_TIMEOUT 60)

# curl-based API tests against the real server (tests/api/run.sh starts it on free ports).
add_test(NAME api COMMAND bash ${CMAKE_SOURCE_DIR}/tests/api/run.sh $<TARGET_FILE:orthogait>)
set_tests_properties(api PROPERTIES TIMEOUT 600)

# SIGTERM while eight clients keep the queue full: every accepted request answered, exit 0.
add_test(NAME api_sigterm_under_load COMMAND bash ${CMAKE_SOURCE_DIR}/tests/api/sigterm_under_load.sh $<TARGET_FILE:orthogait>)
set_tests_properties(api_sigterm_under_load PROPERTIES TIMEOUT 120)

# Every line the server writes (start-up, requests, errors, shutdown) parses as JSON.
add_test(NAME api_json_logs COMMAND bash ${CMAKE_SOURCE_DIR}/tests/api/json_logs.sh $<TARGET_FILE:orthogait>)
set_tests_properties(api_json_logs PROPERTIES TIMEOUT 120)

# Jobs shared through a real redis-server by two replicas, one killed mid-job.
add_test(NAME api_redis_jobs COMMAND bash ${CMAKE_SOURCE_DIR}/tests/api/redis_jobs.sh $<TARGET_FILE:orthogait>)
set_tests_properties(api_redis_jobs PROPERTIES TIMEOUT 300)

# deploy/*.yaml against the Kubernetes schemas and the restricted level (tests/schema, npm ci).
add_test(NAME deploy_manifests COMMAND node --test ${CMAKE_SOURCE_DIR}/tests/schema/kubernetes.test.mjs)
set_tests_properties(deploy_manifests PROPERTIES TIMEOUT 120)

# Real answers of every endpoint against server/openapi.json (Ajv; tests/schema, npm ci).
add_test(NAME openapi_responses COMMAND node --test ${CMAKE_SOURCE_DIR}/tests/schema/openapi.test.mjs)
set_tests_properties(openapi_responses PROPERTIES TIMEOUT 300 ENVIRONMENT "ORTHOGAIT_BIN=$<TARGET_FILE:orthogait>")

# Browser tests: the page on the real server in headless Chromium (tests/browser/page.test.mjs).
add_test(NAME browser COMMAND node --test ${CMAKE_SOURCE_DIR}/tests/browser/page.test.mjs)
set_tests_properties(browser PROPERTIES TIMEOUT 600
  ENVIRONMENT "ORTHOGAIT_BIN=$<TARGET_FILE:orthogait>;ORTHOGAIT_WEB=${CMAKE_SOURCE_DIR}/web")

# The layers' include rule (core at the bottom, no upward include, no cycle), and the check's own
# proof that it catches both faults.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_layers.py ${CMAKE_SOURCE_DIR})
add_test(NAME layering_self_test COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_layers.py --self-test)

# README at most 220 lines, every link in README and docs/ to a file and heading that exist, every
# generated table's markers in place; and the check's proof that it catches each fault.
# The corpus strides whose inputs are in the repository, re-derived (tools/derive_corpus.py needs
# numpy and scipy: tools/setup.sh installs them).
add_test(NAME corpus_rederive COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/derive_corpus.py --check)
# The corpus strides derived from C3D trials (tools/derive_c3d_stride: this project's C3D path).
add_test(NAME corpus_rederive_c3d COMMAND bash ${CMAKE_SOURCE_DIR}/tools/derive_c3d_corpus.sh --check ${CMAKE_BINARY_DIR})
# OpenSim's subject01 posed outside the product reproduces OpenSim's ID (docs/subject_model.md).
add_test(NAME osim_ankle_check COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/osim_ankle_check.py --check)
# The shipped Plug-in Gait trial's hip taken apart outside the product: the own lengths' chain is
# the file's joint centres' model, the height's misplaces the ankle (docs/subject_model.md).
add_test(NAME hip_segment_terms COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/hip_segment_terms.py ${CMAKE_BINARY_DIR} --check)
# The lab's own thigh term from its joint forces on the shipped Plug-in Gait trial: Dempster's
# mass and COM, the proximal radius of gyration about the COM (docs/clinical_c3d.md).
add_test(NAME pig_thigh_terms COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/pig_thigh_terms.py --check)
# The plantarflexor peak's parts give no plate reading where the foot stands off the plates.
add_test(NAME plantarflexor_peak_plates COMMAND bash ${CMAKE_SOURCE_DIR}/tools/plantarflexor_peak.sh --check ${CMAKE_BINARY_DIR})
add_test(NAME docs COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_docs.py ${CMAKE_SOURCE_DIR})
add_test(NAME docs_self_test COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_docs.py --self-test)

# The C3D reader against ezc3d over every C3D file the tests hold (tests/oracle, third_party/ezc3d):
# release builds only, so the sanitizer and fuzz builds do not compile ezc3d.
if(NOT ORTHOGAIT_SANITIZE AND NOT ORTHOGAIT_FUZZ)
  add_subdirectory(oracle)
endif()

# orthogait analyze --out over a folder: one result per trial, a bad file's error in the summary.
add_test(NAME cli_batch COMMAND bash ${CMAKE_SOURCE_DIR}/tests/api/batch_cli.sh $<TARGET_FILE:orthogait>)
set_tests_properties(cli_batch PROPERTIES TIMEOUT 120)

# pagmo's module (core/cmaes_module.hpp): the binary without it beside refuses cmaes with dlopen's
# message, with it beside or in ../lib/orthogait runs cmaes.
if(TARGET og_cmaes)
  add_test(NAME cmaes_module COMMAND bash ${CMAKE_SOURCE_DIR}/tests/api/cmaes_module.sh $<TARGET_FILE:orthogait> $<TARGET_FILE:og_cmaes>)
  set_tests_properties(cmaes_module PROPERTIES TIMEOUT 60)
endif()

# Batches on the service: in memory, and over two replicas sharing a real redis-server.
add_test(NAME api_batches COMMAND bash ${CMAKE_SOURCE_DIR}/tests/api/batch_service.sh $<TARGET_FILE:orthogait> memory)
set_tests_properties(api_batches PROPERTIES TIMEOUT 300)
add_test(NAME api_redis_batches COMMAND bash ${CMAKE_SOURCE_DIR}/tests/api/batch_service.sh $<TARGET_FILE:orthogait> redis)
set_tests_properties(api_redis_batches PROPERTIES TIMEOUT 300)
