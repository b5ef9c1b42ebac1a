# libFuzzer harnesses, one per input path (configure with clang and -DORTHOGAIT_FUZZ=ON;
# tools/fuzz.sh does it and runs each for a bounded time).
foreach(name request_json csv_kinematics mot_kinematics grf_mot trc_markers c3d analysis)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE og_api)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
