# The C3D reader against ezc3d (third_party/ezc3d): a test executable and a tool of their own, so
# the unit tests, the sanitizer and the fuzz builds stay without it.
add_subdirectory(${CMAKE_SOURCE_DIR}/third_party/ezc3d ${CMAKE_BINARY_DIR}/third_party/ezc3d)
add_library(c3d_oracle STATIC c3d_oracle.cpp)
target_link_libraries(c3d_oracle PUBLIC og_api ezc3d_oracle)
target_include_directories(c3d_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(c3d_oracle_tests test_c3d_oracle.cpp)
target_link_libraries(c3d_oracle_tests PRIVATE c3d_oracle GTest::gtest_main)
target_compile_definitions(c3d_oracle_tests PRIVATE ORTHOGAIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(c3d_oracle_tests DISCOVERY_TIMEOUT 60)

add_executable(c3d_oracle_tool c3d_oracle_tool.cpp)
set_target_properties(c3d_oracle_tool PROPERTIES OUTPUT_NAME c3d_oracle)
target_link_libraries(c3d_oracle_tool PRIVATE c3d_oracle)
