add_executable(bench_analysis bench_analysis.cpp)
target_link_libraries(bench_analysis PRIVATE og_api)
add_executable(bench_fit bench_fit.cpp)
target_link_libraries(bench_fit PRIVATE og_api)
add_executable(bench_eom bench_eom.cpp)
target_link_libraries(bench_eom PRIVATE og_api)
# The Simbody peer (Debian's libsimbody-dev, tools/setup.sh), built only here.
find_package(Simbody CONFIG QUIET)
if(Simbody_FOUND)
  add_executable(bench_simbody bench_simbody.cpp)
  target_link_libraries(bench_simbody PRIVATE og_api ${Simbody_LIBRARIES})
  target_include_directories(bench_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  # Simbody 3.7's headers predate C++20's rewritten comparisons (ambiguous operator==).
  set_target_properties(bench_simbody PROPERTIES CXX_STANDARD 17)
  # Debian builds Simbody without NDEBUG, and its State's layout depends on it.
  target_compile_options(bench_simbody PRIVATE -UNDEBUG)
else()
  message(STATUS "Simbody not found: no bench_simbody (tools/setup.sh installs libsimbody-dev)")
endif()
