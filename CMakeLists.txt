cmake_minimum_required(VERSION 3.25)
project(orthogait VERSION 1.0.0 LANGUAGES CXX)  # the OpenAPI document's info.version too

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wpedantic)
option(ORTHOGAIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ORTHOGAIT_FUZZ "Build the libFuzzer harnesses (clang)" OFF)
if(ORTHOGAIT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ORTHOGAIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)
find_package(pugixml REQUIRED)  # formats/osim_model.cpp: the lab's OpenSim model (.osim XML)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)

# data/ compiled into the binary.
set(EMBED_FILES
  anthropometry_csv=${CMAKE_SOURCE_DIR}/data/anthropometry_winter.csv
  foot_geometry_csv=${CMAKE_SOURCE_DIR}/data/foot_geometry_winter.csv
  winter_default_gait_csv=${CMAKE_SOURCE_DIR}/data/winter_default_gait.csv
  winter_appendix_a3_csv=${CMAKE_SOURCE_DIR}/data/winter_appendix_a3_stride.csv
  winter1991_csv=${CMAKE_SOURCE_DIR}/data/winter1991_normal_gait.csv
  td_child_csv=${CMAKE_SOURCE_DIR}/data/td_child_gait.csv
  jensen_child_csv=${CMAKE_SOURCE_DIR}/data/jensen_child_mass_fractions.csv
  corpus_leuven_cp_r1_csv=${CMAKE_SOURCE_DIR}/data/corpus/leuven_cp_r1.csv
  corpus_leuven_cp_r2_csv=${CMAKE_SOURCE_DIR}/data/corpus/leuven_cp_r2.csv
  corpus_leuven_cp_r3_csv=${CMAKE_SOURCE_DIR}/data/corpus/leuven_cp_r3.csv
  corpus_leuven_cp_r4_csv=${CMAKE_SOURCE_DIR}/data/corpus/leuven_cp_r4.csv
  corpus_leuven_cp_l1_csv=${CMAKE_SOURCE_DIR}/data/corpus/leuven_cp_l1.csv
  corpus_leuven_cp_l2_csv=${CMAKE_SOURCE_DIR}/data/corpus/leuven_cp_l2.csv
  corpus_leuven_cp_l3_csv=${CMAKE_SOURCE_DIR}/data/corpus/leuven_cp_l3.csv
  corpus_leuven_adult_l1_csv=${CMAKE_SOURCE_DIR}/data/corpus/leuven_adult_l1.csv
  corpus_opensim_subject01_r1_csv=${CMAKE_SOURCE_DIR}/data/corpus/opensim_subject01_r1.csv
  corpus_btk_pig_flatfoot_full_csv=${CMAKE_SOURCE_DIR}/data/corpus/btk_pig_flatfoot_full.csv
  corpus_bts_btk_561xxa01_csv=${CMAKE_SOURCE_DIR}/data/corpus/bts_btk_561xxa01.csv
  corpus_c3dparser_fmc_bp06_csv=${CMAKE_SOURCE_DIR}/data/corpus/c3dparser_fmc_bp06.csv
  corpus_c3dparser_rbwh_w1_csv=${CMAKE_SOURCE_DIR}/data/corpus/c3dparser_rbwh_w1.csv
  corpus_c3dparser_sydney_gait04_csv=${CMAKE_SOURCE_DIR}/data/corpus/c3dparser_sydney_gait04.csv)
set(EMBED_DEPS)
foreach(pair IN LISTS EMBED_FILES)
  string(REGEX REPLACE "^[^=]*=" "" path "${pair}")
  list(APPEND EMBED_DEPS ${path})
endforeach()
set(EMBED_OUT ${CMAKE_BINARY_DIR}/generated/embedded_data.cpp)
string(REPLACE ";" "\\;" EMBED_ARG "${EMBED_FILES}")
add_custom_command(OUTPUT ${EMBED_OUT}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBED_OUT} "-DFILES=${EMBED_ARG}" -DHEADER=embedded_data.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${EMBED_DEPS} ${CMAKE_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding data/")

add_library(og_core STATIC
  core/anthropometry.cpp core/chain.cpp core/chain_stretch.cpp core/chain_evaluation.cpp core/csv_table.cpp
  core/hat_com_calibration.cpp
  core/forward_dynamics.cpp core/fit_interval.cpp core/moment_fit.cpp core/window_fit.cpp core/cmaes_module.cpp core/stiffness.cpp core/gait_cycle.cpp
  core/gait_events.cpp core/gait_kinematics.cpp core/inverse_dynamics.cpp core/landing.cpp core/support.cpp core/coupled_split.cpp core/cop_prior.cpp core/vertical_force_deconvolution.cpp core/model.cpp
  core/foot_positions.cpp core/root_loads.cpp core/fit_sensitivity.cpp
  core/newton_euler.cpp core/passive_element.cpp core/periodic_lowpass.cpp core/quasi_stiffness.cpp
  core/sin_cos.cpp core/sin_cos_avx.cpp core/sin_cos_avx512.cpp
  ${EMBED_OUT})
# The only files with AVX and AVX-512 code; core/sin_cos.cpp calls each only on a CPU that has it.
set_source_files_properties(core/sin_cos_avx.cpp PROPERTIES COMPILE_OPTIONS -mavx)
set_source_files_properties(core/sin_cos_avx512.cpp PROPERTIES COMPILE_OPTIONS -mavx512f)
target_include_directories(og_core PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/core)
target_link_libraries(og_core PUBLIC Eigen3::Eigen NLopt::nlopt Threads::Threads PkgConfig::SLEEF)
# pagmo (Debian libpagmo-dev) gives the window search CMA-ES (docs/fit_windows.md), in its own
# module, og_cmaes (core/cmaes_box_search.cpp, its C entry point in core/cmaes_box_search.h), that
# core/cmaes_module.cpp loads with dlopen when a fit first asks for cmaes: libpagmo's shared
# libraries cost 60-100 ms of every process's start-up when linked (docs/performance.md). The module
# is written beside the executables (bin/); installed, it goes beside the binary or in
# ../lib/orthogait (Dockerfile). Without pagmo the build is complete and `cmaes` is refused with a
# message saying so. Not in the sanitizer or fuzzing builds: with AddressSanitizer on, Eigen
# allocates with its own aligned malloc, while Debian's libpagmo was built with the glibc one, so
# freeing a pagmo::cmaes (its Eigen members are allocated inside the library) is a
# heap-buffer-overflow in our code's inline destructor.
find_package(Pagmo QUIET)
if(Pagmo_FOUND AND NOT ORTHOGAIT_SANITIZE AND NOT ORTHOGAIT_FUZZ)
  add_library(og_cmaes MODULE core/cmaes_box_search.cpp)
  target_link_libraries(og_cmaes PRIVATE Pagmo::pagmo)
  set_target_properties(og_cmaes PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  set_source_files_properties(core/cmaes_module.cpp PROPERTIES COMPILE_DEFINITIONS ORTHOGAIT_HAVE_PAGMO)
  target_link_libraries(og_core PUBLIC ${CMAKE_DL_LIBS})
  # Whatever links og_core may load it: built with them.
  add_dependencies(og_core og_cmaes)
elseif(Pagmo_FOUND)
  message(STATUS "pagmo left out of the sanitizer/fuzzing build: the fit's cmaes search is not built")
else()
  message(STATUS "pagmo not found (libpagmo-dev): the fit's cmaes search is not built")
endif()

# Every reader and writer of formats/: a new format is its reader file, its row in
# formats/registry.cpp and its test (docs/formats.md), with no list to edit here.
file(GLOB FORMAT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/formats/*.cpp)
# Everything above core/ compiled once, as objects: into og_api with the validation's tables
# compiled in, and into write_validated_tables, which derives those tables
# (validation/table_derivation.hpp).
add_library(og_api_objects OBJECT
  analysis/default_gait.cpp analysis/fit_agreement.cpp analysis/grf_plausibility.cpp analysis/mass_from_plates.cpp
  analysis/hip_centres.cpp analysis/lab_reference.cpp analysis/measured_feet.cpp analysis/plate_contacts.cpp
  analysis/moment_uncertainty.cpp analysis/corpus_coverage.cpp analysis/mirrored_sides.cpp analysis/names.cpp analysis/pipeline.cpp analysis/legs_off_plates.cpp analysis/plate_grf.cpp analysis/processing_choice.cpp analysis/report.cpp
  analysis/subject_model.cpp analysis/walk_criteria.cpp
  analysis/foot_floor_points.cpp
  analysis/sampled_series.cpp analysis/summary.cpp
  ${FORMAT_SOURCES}
  validation/force_plate_sets.cpp validation/recordings.cpp validation/support_validation.cpp
  validation/table_derivation.cpp validation/corpus_report.cpp validation/k_interval_validation.cpp
  api/batch_summary.cpp api/request_json.cpp api/request_fields.cpp api/response_json.cpp
  api/model_request.cpp api/corpus_json.cpp api/measurements_json.cpp)
target_link_libraries(og_api_objects PUBLIC og_core nlohmann_json::nlohmann_json pugixml::pugixml)

add_executable(write_validated_tables tools/write_validated_tables.cpp
  validation/validated_tables_derived.cpp $<TARGET_OBJECTS:og_api_objects>)
target_link_libraries(write_validated_tables PRIVATE og_api_objects)
set_target_properties(write_validated_tables PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
# The kinematics-only faults' diagnostic (docs/kinematics_only_faults.md), on the derived
# tables' fallback like write_validated_tables: it reads no compiled-in table.
add_executable(kinematics_only_faults tools/kinematics_only_faults.cpp
  validation/validated_tables_derived.cpp $<TARGET_OBJECTS:og_api_objects>)
target_link_libraries(kinematics_only_faults PRIVATE og_api_objects)
set_target_properties(kinematics_only_faults PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
# The kinematics' vertical force by segment against the plates (docs/plantarflexor_peak.md).
add_executable(vertical_force_segments tools/vertical_force_segments.cpp
  validation/validated_tables_derived.cpp $<TARGET_OBJECTS:og_api_objects>)
target_link_libraries(vertical_force_segments PRIVATE og_api_objects)
set_target_properties(vertical_force_segments PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
set(VALIDATED_TABLES_OUT ${CMAKE_BINARY_DIR}/generated/validated_tables.cpp)
add_custom_command(OUTPUT ${VALIDATED_TABLES_OUT}
  COMMAND write_validated_tables ${VALIDATED_TABLES_OUT}
  DEPENDS write_validated_tables
  COMMENT "Deriving the validation's tables")

add_library(og_api STATIC $<TARGET_OBJECTS:og_api_objects> ${VALIDATED_TABLES_OUT})
target_link_libraries(og_api PUBLIC og_core nlohmann_json::nlohmann_json pugixml::pugixml)

# One corpus stride from a clinical C3D trial (data/corpus/PROVENANCE.md; ctest corpus_rederive_c3d).
add_executable(derive_c3d_stride tools/derive_c3d_stride.cpp)
target_link_libraries(derive_c3d_stride PRIVATE og_api)
set_target_properties(derive_c3d_stride PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# Issue 30's two kinematics-only defaults on every corpus leg (docs/subject_model.md).
add_executable(kinematics_only_defaults tools/kinematics_only_defaults.cpp)
target_link_libraries(kinematics_only_defaults PRIVATE og_api)
set_target_properties(kinematics_only_defaults PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# The corpus's kinematics-only figures against our bottom-up as every stride's reference
# (docs/corpus.md).
add_executable(bottom_up_reference tools/bottom_up_reference.cpp)
target_link_libraries(bottom_up_reference PRIVATE og_api)
set_target_properties(bottom_up_reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

set(OPENAPI_OUT ${CMAKE_BINARY_DIR}/generated/embedded_openapi.cpp)
add_custom_command(OUTPUT ${OPENAPI_OUT}
  COMMAND ${CMAKE_COMMAND} -DOUT=${OPENAPI_OUT} "-DFILES=openapi_json=${CMAKE_SOURCE_DIR}/server/openapi.json"
          -DHEADER=server/embedded_openapi.hpp -P ${CMAKE_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/server/openapi.json ${CMAKE_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding server/openapi.json")

pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(HIREDIS REQUIRED IMPORTED_TARGET hiredis)
add_library(og_server STATIC
  server/access_log.cpp server/auth.cpp server/batch_feeder.cpp server/batch_routes.cpp
  server/memory_batch_queue.cpp server/redis_batch_queue.cpp server/redis_connection.cpp
  server/compute_pool.cpp server/cors.cpp server/cpu_quota.cpp
  server/error_response.cpp server/http_adapter.cpp server/job_runner.cpp server/job_state.cpp
  server/job_store_factory.cpp server/memory_job_store.cpp server/redis_job_store.cpp
  server/limits.cpp server/log.cpp server/metrics.cpp server/random_id.cpp server/request_id.cpp server/router.cpp
  server/routes.cpp server/serve_options.cpp server/service.cpp server/static_files.cpp
  ${OPENAPI_OUT})
target_link_libraries(og_server PUBLIC og_api PkgConfig::HTTPLIB PkgConfig::HIREDIS)

add_subdirectory(cli)

option(ORTHOGAIT_TESTS "Build the unit tests" ON)
if(ORTHOGAIT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ORTHOGAIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
option(ORTHOGAIT_BENCH "Build the benchmarks" ON)
if(ORTHOGAIT_BENCH)
  add_subdirectory(bench)
endif()
