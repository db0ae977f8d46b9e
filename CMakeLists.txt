cmake_minimum_required(VERSION 3.20)
project(sphflume LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O3 without -ffast-math: results must not depend on the compiler reordering sums.
# Built where it runs (make builds on the user's machine), so -march=native is safe; no
# -ffast-math, so sums are not reordered behind our back (-fno-math-errno only lets sqrt inline).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -march=native -fno-math-errno")
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(OpenMP REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Boost REQUIRED COMPONENTS unit_test_framework iostreams system filesystem)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# The presets (src/io/presets.toml) compiled in as text.
file(READ ${CMAKE_SOURCE_DIR}/src/io/presets.toml SPHFLUME_PRESETS_TOML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/io/presets.toml)
configure_file(${CMAKE_SOURCE_DIR}/src/io/presets.cpp.in ${CMAKE_BINARY_DIR}/generated/presets.cpp @ONLY)
set(SPHFLUME_SCENE_READER_SOURCES
  src/io/scene/toml_text.cpp src/io/scene/sections.cpp src/io/scene/wavemaker.cpp
  src/io/scene/physics.cpp src/io/scene/cost.cpp src/io/scene/parse_scene.cpp ${CMAKE_BINARY_DIR}/generated/presets.cpp
  src/sph/effects.cpp)

# `make fuzz`: only the scene reader, built with clang's libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer, and toml++ compiled in (header-only) so it is instrumented too.
option(SPHFLUME_FUZZ "Build only the scene-reader fuzz target (clang)" OFF)
if(SPHFLUME_FUZZ)
  add_executable(fuzz_scene tests/fuzz/fuzz_scene.cpp ${SPHFLUME_SCENE_READER_SOURCES} src/waves/dispersion.cpp src/waves/wavemaker.cpp
                 src/flume/piston.cpp)
  target_include_directories(fuzz_scene PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_compile_options(fuzz_scene PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  # toml++ 3.3.0 asserts a parser invariant that "[" at the end of a line breaks, and then
  # reports the syntax error properly; the GCC-built library the program links compiles the
  # assert out, so the fuzz build does too (it would otherwise stop at that first input).
  target_compile_definitions(fuzz_scene PRIVATE TOML_EXCEPTIONS=1 TOML_HEADER_ONLY=1)
  target_compile_options(fuzz_scene PRIVATE -include ${CMAKE_SOURCE_DIR}/tests/fuzz/toml_no_assert.hpp)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_scene PRIVATE GSL::gsl Eigen3::Eigen)
  return()
endif()

# `make test-sanitize`: everything built with AddressSanitizer and UndefinedBehaviorSanitizer.
option(SPHFLUME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SPHFLUME_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# What a run's results depend on, hashed into generated/solver_identity.hpp (the run cache's key).
# Of src/waves only what the solver, the flume and the scene reader include (directly or through
# another waves file) counts: a new theory used by the studies alone keeps the cached runs.
file(GLOB_RECURSE SPHFLUME_SOLVER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/sph/* ${CMAKE_SOURCE_DIR}/src/flume/*
  ${CMAKE_SOURCE_DIR}/src/base/* ${CMAKE_SOURCE_DIR}/src/io/scene/* ${CMAKE_SOURCE_DIR}/src/io/scene.hpp
  ${CMAKE_SOURCE_DIR}/src/io/presets.toml)
set(scan_queue ${SPHFLUME_SOLVER_SOURCES})
set(solver_waves_files "")
while(scan_queue)
  list(POP_FRONT scan_queue scanned)
  if(NOT scanned MATCHES "\\.(hpp|cpp)$")
    continue()
  endif()
  file(STRINGS "${scanned}" wave_includes REGEX "^#include \"waves/[a-z_]+\\.hpp\"")
  foreach(line IN LISTS wave_includes)
    string(REGEX REPLACE "^#include \"waves/([a-z_]+)\\.hpp\".*" "\\1" stem "${line}")
    foreach(f ${CMAKE_SOURCE_DIR}/src/waves/${stem}.hpp ${CMAKE_SOURCE_DIR}/src/waves/${stem}.cpp)
      if(EXISTS "${f}" AND NOT f IN_LIST solver_waves_files)
        list(APPEND solver_waves_files "${f}")
        list(APPEND scan_queue "${f}")
      endif()
    endforeach()
  endforeach()
endwhile()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SPHFLUME_SOLVER_SOURCES} ${solver_waves_files})
list(APPEND SPHFLUME_SOLVER_SOURCES ${solver_waves_files})
string(REPLACE ";" "\n" SPHFLUME_SOLVER_SOURCE_LINES "${SPHFLUME_SOLVER_SOURCES}")
file(WRITE ${CMAKE_BINARY_DIR}/generated/solver_sources.txt "${SPHFLUME_SOLVER_SOURCE_LINES}\n")
set(SPHFLUME_IDENTITY_HEADER ${CMAKE_BINARY_DIR}/generated/solver_identity.hpp)
add_custom_command(OUTPUT ${SPHFLUME_IDENTITY_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SPHFLUME_IDENTITY_HEADER} -DSOURCES_FILE=${CMAKE_BINARY_DIR}/generated/solver_sources.txt
          "-DIDENTITY_EXTRA=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}"
          -P ${CMAKE_SOURCE_DIR}/cmake/solver_identity.cmake
  DEPENDS ${SPHFLUME_SOLVER_SOURCES} ${CMAKE_SOURCE_DIR}/cmake/solver_identity.cmake ${CMAKE_SOURCE_DIR}/CMakeLists.txt
  COMMENT "Hashing the solver sources (run-cache identity)")

# The library: solver core, flume, wave theory, input/output. The CLI and tests link it.
add_library(sphflume_core STATIC
  src/sph/neighbour_grid.cpp
  src/sph/neighbour_list.cpp
  src/sph/particles.cpp
  src/sph/neighbours.cpp
  src/sph/health.cpp
  src/sph/solver.cpp
  src/sph/rates.cpp
  src/sph/time_step.cpp
  src/sph/integrators.cpp
  src/sph/solver_state.cpp
  src/flume/flume_builder.cpp
  src/flume/gauges.cpp
  src/flume/piston.cpp
  src/flume/simulation.cpp
  src/flume/samples.cpp
  src/flume/wave_heights.cpp
  src/flume/standing_wave.cpp
  src/flume/calibration.cpp
  src/flume/active_absorption.cpp
  src/flume/paddle_reflection.cpp
  src/waves/dispersion.cpp
  src/waves/wavemaker.cpp
  src/waves/runup.cpp
  src/waves/harmonics.cpp
  src/waves/obstacle.cpp
  src/waves/reflection.cpp
  src/waves/damped_oscillation.cpp
  src/waves/solitary.cpp
  src/waves/stream_function.cpp
  src/reference/fd_weights.cpp
  src/reference/potential_tank.cpp
  src/reference/reference_run.cpp
  ${SPHFLUME_SCENE_READER_SOURCES}
  src/io/outputs.cpp
  src/io/atomic_file.cpp
  src/io/checkpoint.cpp
  src/io/vtu_writer.cpp
  src/io/plots.cpp
  src/io/preview.cpp
  src/io/csv.cpp
  src/io/figure.cpp
  src/io/tex.cpp
  src/studies/sweep.cpp
  src/studies/run_cache.cpp
  src/studies/slurm_backend.cpp
  src/studies/study.cpp
  src/studies/stability_analysis.cpp
  ${SPHFLUME_IDENTITY_HEADER}
)
# GCC 12 reports -Wmaybe-uninitialized inside Eigen's AVX-512 packet code (a known false
# positive of that compiler with -march=native); silence it for the files that use Eigen only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/waves/obstacle.cpp src/waves/harmonics.cpp src/waves/reflection.cpp
    src/waves/stream_function.cpp src/reference/potential_tank.cpp
    PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
  # and -Wrestrict inside std::string's operator+ (GCC bug 105651), which the scene reader's messages trip.
  set_source_files_properties(${SPHFLUME_SCENE_READER_SOURCES} PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized;-Wno-restrict")
endif()
target_include_directories(sphflume_core PUBLIC ${CMAKE_SOURCE_DIR}/src PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(sphflume_core PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen GSL::gsl
  PkgConfig::TOMLPP nlohmann_json::nlohmann_json
  Boost::iostreams Boost::system Boost::filesystem)
target_compile_definitions(sphflume_core PUBLIC TOML_EXCEPTIONS=1)

# The studies: every file under src/studies/ but the skeleton (in the library above) is one
# study and registers itself (studies::register_study); adding a study is adding its file. An
# object library, so that each study's registration is linked in though nothing calls it by name.
file(GLOB SPHFLUME_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/studies/*.cpp)
list(REMOVE_ITEM SPHFLUME_STUDY_SOURCES ${CMAKE_SOURCE_DIR}/src/studies/sweep.cpp ${CMAKE_SOURCE_DIR}/src/studies/study.cpp
  ${CMAKE_SOURCE_DIR}/src/studies/run_cache.cpp ${CMAKE_SOURCE_DIR}/src/studies/slurm_backend.cpp
  ${CMAKE_SOURCE_DIR}/src/studies/stability_analysis.cpp)
add_library(sphflume_studies OBJECT ${SPHFLUME_STUDY_SOURCES})
target_link_libraries(sphflume_studies PUBLIC sphflume_core)

add_executable(sphflume
  src/cli/main.cpp
  src/cli/run_command.cpp
  src/cli/load_flume.cpp
  src/cli/run_files.cpp
  src/cli/reference_command.cpp
  src/cli/threads.cpp
  src/cli/preview_command.cpp
  src/cli/theory_command.cpp
  src/cli/bench_command.cpp
  src/cli/reflect_command.cpp
  src/cli/study_command.cpp
  src/cli/presets_command.cpp
  src/cli/claims_command.cpp
)
target_link_libraries(sphflume PRIVATE sphflume_studies sphflume_core CLI11::CLI11)

enable_testing()
# Labels: unit, regression-short (seconds to a minute), regression (minutes), stability, integration
# (the built programs together: the Slurm backend).
function(sphflume_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sphflume_studies sphflume_core Boost::unit_test_framework)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
    SPHFLUME_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name} --log_level=test_suite)
  set_tests_properties(${name} PROPERTIES LABELS ${label})
endfunction()
sphflume_test(test_kernels unit tests/unit/test_kernels.cpp)
sphflume_test(test_neighbours unit tests/unit/test_neighbours.cpp)
sphflume_test(test_eos unit tests/unit/test_eos.cpp)
sphflume_test(test_waves unit tests/unit/test_waves.cpp)
sphflume_test(test_stream_function unit tests/unit/test_stream_function.cpp)
sphflume_test(test_reference_tank unit tests/unit/test_reference_tank.cpp)
sphflume_test(test_effects unit tests/unit/test_effects.cpp)
sphflume_test(test_scene_claims unit tests/unit/test_scene_claims.cpp)
sphflume_test(test_flume_builder unit tests/unit/test_flume_builder.cpp)
sphflume_test(test_output_sampling unit tests/unit/test_output_sampling.cpp)
sphflume_test(test_integrators unit tests/unit/test_integrators.cpp)
sphflume_test(test_gauges unit tests/unit/test_gauges.cpp)
sphflume_test(test_scene_errors unit tests/unit/test_scene_errors.cpp)
sphflume_test(test_run_cache unit tests/unit/test_run_cache.cpp)
target_compile_definitions(test_run_cache PRIVATE SPHFLUME_EXECUTABLE="$<TARGET_FILE:sphflume>")
add_dependencies(test_run_cache sphflume)
sphflume_test(test_preview unit tests/unit/test_preview.cpp)
sphflume_test(test_claims unit tests/unit/test_claims.cpp)
sphflume_test(test_stability_analysis unit tests/unit/test_stability_analysis.cpp)
sphflume_test(test_study_skeleton unit tests/unit/test_study_skeleton.cpp)
sphflume_test(test_bench unit tests/unit/test_bench.cpp)
add_dependencies(test_bench sphflume)
sphflume_test(test_still_tank regression-short tests/regression/test_still_tank.cpp)
sphflume_test(test_piston_wave regression tests/regression/test_piston_wave.cpp)
sphflume_test(test_determinism regression-short tests/regression/test_determinism.cpp)
sphflume_test(test_wave_decay_short regression-short tests/regression/test_wave_decay_short.cpp)
sphflume_test(test_dissipation_short regression-short tests/regression/test_dissipation_short.cpp)
sphflume_test(test_open_boundary_short regression-short tests/regression/test_open_boundary_short.cpp)
sphflume_test(test_validation_short regression-short tests/regression/test_validation_short.cpp)
sphflume_test(test_breakwater_short regression-short tests/regression/test_breakwater_short.cpp)
sphflume_test(test_second_order_short regression-short tests/regression/test_second_order_short.cpp)
sphflume_test(test_calibration_short regression-short tests/regression/test_calibration_short.cpp)
sphflume_test(test_solitary_short regression-short tests/regression/test_solitary_short.cpp)
sphflume_test(test_absorption_short regression-short tests/regression/test_absorption_short.cpp)
sphflume_test(test_reference_flume regression-short tests/regression/test_reference_flume.cpp)
sphflume_test(test_restart stability tests/stability/test_restart.cpp)
sphflume_test(test_blowup stability tests/stability/test_blowup.cpp)
sphflume_test(test_stability_short stability tests/stability/test_stability_short.cpp)
sphflume_test(test_paddle_work stability tests/stability/test_paddle_work.cpp)
sphflume_test(test_write_failure stability tests/stability/test_write_failure.cpp)
# The Slurm backend on a single-host cluster (tools/slurm-local.sh, as root): runs the built
# sphflume, so it is built first; skipped (exit 77) where Slurm cannot start.
sphflume_test(test_slurm_backend integration tests/integration/test_slurm_backend.cpp)
target_compile_definitions(test_slurm_backend PRIVATE SPHFLUME_EXECUTABLE="$<TARGET_FILE:sphflume>")
add_dependencies(test_slurm_backend sphflume)
set_tests_properties(test_slurm_backend PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1800)
set_tests_properties(test_scene_errors test_preview test_claims test_bench test_restart test_blowup test_write_failure PROPERTIES ENVIRONMENT "SPHFLUME_BIN=$<TARGET_FILE:sphflume>")
