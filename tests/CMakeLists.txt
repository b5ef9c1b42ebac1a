find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(unit_tests
  unit/test_chain_eom.cpp
  unit/test_periodic_lowpass.cpp
  unit/test_winter_validation.cpp
  unit/test_request_mapping.cpp
  unit/test_pipeline.cpp
  unit/test_data_regeneration.cpp
  unit/test_moment_fit.cpp
  unit/test_fit_pipeline.cpp
  unit/test_stiffness.cpp unit/test_moment_uncertainty.cpp unit/test_grf_plausibility.cpp
  unit/test_gait_events.cpp
  unit/test_kinematics_text.cpp unit/test_opensim_convention.cpp unit/test_plate_grf.cpp unit/test_result_export.cpp unit/test_marker_kinematics.cpp
  unit/test_robustness.cpp
  unit/test_segment_stretch.cpp)
target_link_libraries(unit_tests PRIVATE og_api GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE ORTHOGAIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# curl-based API tests against the real server (tests/api/run.sh starts it on free ports).
add_test(NAME api COMMAND bash ${CMAKE_SOURCE_DIR}/tests/api/run.sh $<TARGET_FILE:orthogait>)
set_tests_properties(api PROPERTIES TIMEOUT 600)

# Browser tests: the page on the real server in headless Chromium (tests/browser/page.test.mjs).
add_test(NAME browser COMMAND node --test ${CMAKE_SOURCE_DIR}/tests/browser/page.test.mjs)
set_tests_properties(browser PROPERTIES TIMEOUT 600
  ENVIRONMENT "ORTHOGAIT_BIN=$<TARGET_FILE:orthogait>;ORTHOGAIT_WEB=${CMAKE_SOURCE_DIR}/web")
