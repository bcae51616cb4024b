cmake_minimum_required(VERSION 3.22)
project(twolink VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Trajectory planning and tip-speed control for two-link planar arms")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# BUILD_TESTING (default ON) and enable_testing(), when twolink is the top-level project.
# CTEST_TARGETS_ADDED keeps CTest's dashboard targets (Nightly, Experimental, ...) out of
# the build tree.
if(PROJECT_IS_TOP_LEVEL)
  set_property(GLOBAL PROPERTY CTEST_TARGETS_ADDED 1)
  include(CTest)
endif()
# compile_commands.json for clang-tidy (tools/tidy.sh) and editors, unless
# -DCMAKE_EXPORT_COMPILE_COMMANDS=OFF (CMake itself creates the cache entry, empty).
if("${CMAKE_EXPORT_COMPILE_COMMANDS}" STREQUAL "")
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON CACHE BOOL "Write compile_commands.json" FORCE)
endif()

option(TWOLINK_BUILD_APP "Build the twolink command-line tool" ON)
if(DEFINED BUILD_TESTING)
  set(TWOLINK_TESTS_DEFAULT ${BUILD_TESTING})
else()
  set(TWOLINK_TESTS_DEFAULT ON)
endif()
option(TWOLINK_BUILD_TESTS "Build the tests (default: BUILD_TESTING)" ${TWOLINK_TESTS_DEFAULT})
option(TWOLINK_BUILD_BENCHMARKS "Build the benchmarks (twolink_bench)" ON)
option(TWOLINK_BUILD_EXAMPLES "Build the numbered examples (examples/), run as tests" ON)
option(TWOLINK_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(TWOLINK_WERROR "Treat compiler warnings in twolink's own targets as errors (CI)" OFF)
option(TWOLINK_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (clang only; instruments every target)" OFF)
# TWOLINK_BUILD_PYTHON (the `twolink` Python module) is defined in python/: ON when
# pybind11, Python and NumPy are found.
option(TWOLINK_MULTIVERSION "Also compile the hot loops (speed fit, optimal solver) for x86-64-v3 (AVX2, FMA), chosen at load time" ON)

include(GNUInstallDirs)

# A name in target_link_libraries that is not a target is an error at configure time,
# not a missing library or header at build time (CMake 3.23+; tests/ exempts KDL, which
# has no imported target). This is what lets tools/check_build_options.sh catch a wrong
# option combination by configuring alone.
set(CMAKE_LINK_LIBRARIES_ONLY_TARGETS ON)

# The fuzzers: every target is instrumented for coverage (fuzzer-no-link) and built
# under ASan + UBSan; only the harnesses link libFuzzer's driver (fuzz/CMakeLists.txt).
if(TWOLINK_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TWOLINK_BUILD_FUZZERS needs clang (CXX=clang++), got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-divide-by-zero
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-divide-by-zero)
endif()

if(TWOLINK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-divide-by-zero -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-divide-by-zero)
endif()

# Warnings for our own targets only.
function(twolink_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion
                                           # g++ 12 false positive on std::string concatenation (GCC PR 105651)
                                           $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(TWOLINK_WERROR)
    # g++ 12 warns maybe-uninitialized inside libstdc++'s <regex> at -O1 with the
    # sanitizers (tests/test_plot.cpp): a warning still, never an error.
    target_compile_options(${target} PRIVATE -Werror
                           $<$<CXX_COMPILER_ID:GNU>:-Wno-error=maybe-uninitialized>)
  endif()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# --- Core library: depends on Eigen alone -------------------------------------

add_library(twolink
  src/method.cpp
  src/motion.cpp
  src/status.cpp
  src/problem.cpp
  src/limits.cpp
  src/options.cpp
  src/paper_arm.cpp
  src/arm.cpp
  src/spline.cpp
  src/rest_spline.cpp
  src/trajectory.cpp
  src/path.cpp
  src/profile.cpp
  src/scaling.cpp
  src/speed_fit.cpp
  src/dynamics.cpp
  src/limit_checks.cpp
  src/paper/plan_paper.cpp
  src/paper/entry.cpp
  src/tip_speed.cpp
  src/corner_blend.cpp
  src/geometric_path.cpp
  src/path_refinement.cpp
  src/position_limits.cpp
  src/cell/cell.cpp
  src/cell/validate.cpp
  src/cell/clearance_check.cpp
  src/optimal/path.cpp
  src/optimal/constraints.cpp
  src/optimal/reachability.cpp
  src/optimal/continuous_check.cpp
  src/optimal/time_law.cpp
  src/optimal/profile_report.cpp
  src/optimal/plan_optimal.cpp
  src/optimal/entry.cpp
  src/optimal/st_legs.cpp
  src/optimal/st_passing.cpp
  src/optimal/st_search.cpp
  src/optimal/st_moving.cpp
  src/result.cpp
  src/planner.cpp
  src/stop.cpp
  src/program/blend_moves.cpp
  src/program/join.cpp
  src/program/joined_report.cpp
  src/program/stop_corners.cpp
  src/program/plan_program.cpp
  src/simulation/simulate.cpp
  src/jerk/grid.cpp src/jerk/ipm.cpp src/jerk/ipm_step.cpp src/jerk/ipm_blocks.cpp src/jerk/ipm_kkt.cpp src/jerk/check.cpp src/jerk/plan.cpp
  src/jerk/seven_segment.cpp src/jerk/start.cpp src/jerk/plan_jerk.cpp)
add_library(twolink::twolink ALIAS twolink)
target_include_directories(twolink PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# src/ holds the internal headers (checks, the methods' workspaces).
target_include_directories(twolink PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(twolink PUBLIC Eigen3::Eigen)
target_compile_features(twolink PUBLIC cxx_std_20)
set_target_properties(twolink PROPERTIES POSITION_INDEPENDENT_CODE ON)
twolink_warnings(twolink)
# Boost.Math (headers only): Brent's method for the peaks of the reported maxima.
# Included privately, not linked as a target: the installed package then needs no Boost.
find_package(Boost 1.74 REQUIRED)
target_include_directories(twolink SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
# The fallback of the jerk-limited method's interior point: Ipopt, pkg-config name `ipopt`
# (Debian coinor-libipopt-dev). Optional: without it the core library depends on Eigen
# alone, and a jerk-limited solve the interior point cannot finish ends not_converged
# saying the fallback is not built in. The imported target PkgConfig::TWOLINK_IPOPT is
# re-created by the installed package config (cmake/twolinkConfig.cmake.in), which a
# static twolink needs at the consumer's link.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(TWOLINK_IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
option(TWOLINK_WITH_IPOPT "Build the Ipopt fallback of the jerk-limited solver (default: ON when Ipopt is found)"
       ${TWOLINK_IPOPT_FOUND})
if(TWOLINK_WITH_IPOPT)
  if(NOT TWOLINK_IPOPT_FOUND)
    message(FATAL_ERROR "TWOLINK_WITH_IPOPT=ON but pkg-config finds no `ipopt` (Debian: coinor-libipopt-dev); "
                        "configure with -DTWOLINK_WITH_IPOPT=OFF to build without the fallback")
  endif()
  target_sources(twolink PRIVATE src/jerk/nlp.cpp)
  target_compile_definitions(twolink PRIVATE TWOLINK_WITH_IPOPT)
  target_link_libraries(twolink PRIVATE PkgConfig::TWOLINK_IPOPT)
  set(TWOLINK_WITH_IPOPT_CXX true)
else()
  set(TWOLINK_WITH_IPOPT_CXX false)
endif()
if(TWOLINK_MULTIVERSION)
  target_compile_definitions(twolink PRIVATE TWOLINK_MULTIVERSION)
endif()
# The speed fit takes square roots of non-negative numbers only: without errno to
# set, the compiler takes them four at a time (the same values, correctly rounded).
set_source_files_properties(src/speed_fit.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# After TWOLINK_WITH_IPOPT: version.hpp says whether the fallback is built in.
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/twolink/version.hpp @ONLY)

# --- I/O layer and command-line tool ------------------------------------------
# twolink_io: the CLI, the tests and the benchmarks all read the paper example through it.
if(TWOLINK_BUILD_APP OR TWOLINK_BUILD_TESTS OR TWOLINK_BUILD_BENCHMARKS OR TWOLINK_BUILD_FUZZERS)
  find_package(yaml-cpp REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(fmt REQUIRED)
  # yaml-cpp 0.7 exports `yaml-cpp`, later versions `yaml-cpp::yaml-cpp`.
  if(TARGET yaml-cpp::yaml-cpp)
    set(TWOLINK_YAML_TARGET yaml-cpp::yaml-cpp)
  else()
    set(TWOLINK_YAML_TARGET yaml-cpp)
  endif()

  # The paper's example, built into the binary so `twolink paper` needs no file.
  file(READ data/paper-61.yaml TWOLINK_PAPER_61_YAML)
  file(READ data/paper-121.yaml TWOLINK_PAPER_121_YAML)
  configure_file(io/paper_example_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/paper_example_data.cpp @ONLY)

  # The viewer page (viewer/): assembled and embedded at build time, again whenever one
  # of its files changes. Every file page.html includes must be listed here.
  set(TWOLINK_VIEWER_FILES page.html viewer.css js/data.js js/cell.js js/plane.js js/plots.js
      js/main.js vendor/uplot/uPlot.iife.min.js vendor/uplot/uPlot.min.css)
  list(TRANSFORM TWOLINK_VIEWER_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/
       OUTPUT_VARIABLE TWOLINK_VIEWER_PATHS)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp
    COMMAND ${CMAKE_COMMAND} -DVIEWER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/viewer
            "-DFILES=${TWOLINK_VIEWER_FILES}"
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp
            -DPAGE_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_template.html
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_viewer.cmake
    DEPENDS ${TWOLINK_VIEWER_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_viewer.cmake
    COMMENT "Embedding the viewer page (viewer/)"
    VERBATIM)

  add_library(twolink_io STATIC
    io/config.cpp
    io/config_path.cpp
    io/config_program.cpp
    io/config_cell.cpp
    io/config_ros.cpp
    io/plan_writer.cpp
    io/joint_trajectory.cpp
    io/ros_yaml.cpp
    io/planned_motion.cpp
    io/plan_check.cpp
    io/simulation_io.cpp
    io/figures_simulation.cpp
    io/atomic_dir.cpp
    io/own_files.cpp
    io/csv.cpp
    io/paper_example.cpp
    io/method_comparison.cpp
    io/plan_folder_reader.cpp
    io/gnuplot.cpp
    io/figure_script.cpp
    io/figures.cpp
    io/figures_speed_fit.cpp
    io/figures_motion.cpp
    io/figures_cell.cpp
    io/paper_report.cpp
    io/figure_data.cpp
    io/viewer.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/paper_example_data.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp)
  target_include_directories(twolink_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io/include)
  target_link_libraries(twolink_io PUBLIC twolink::twolink PRIVATE ${TWOLINK_YAML_TARGET}
                        nlohmann_json::nlohmann_json fmt::fmt)
  twolink_warnings(twolink_io)
endif()

if(TWOLINK_BUILD_APP)
  find_package(CLI11 REQUIRED)
  add_executable(twolink_cli app/main.cpp app/report.cpp app/report_arm.cpp app/arm_commands.cpp)
  set_target_properties(twolink_cli PROPERTIES OUTPUT_NAME twolink)
  target_link_libraries(twolink_cli PRIVATE twolink_io CLI11::CLI11 fmt::fmt)
  twolink_warnings(twolink_cli)
  install(TARGETS twolink_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(TWOLINK_BUILD_TESTS)
  enable_testing()  # also when BUILD_TESTING is OFF but TWOLINK_BUILD_TESTS is ON
  add_subdirectory(tests)
endif()

# Debian's interpreter has python3-numpy; a pyenv shim first on PATH may not.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the twolink module")
endif()
if(TARGET twolink_io)  # the module wraps the I/O layer too
  add_subdirectory(python)
endif()

if(TWOLINK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(TWOLINK_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(TWOLINK_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# --- Install and export: find_package(twolink CONFIG) -------------------------
include(CMakePackageConfigHelpers)
install(TARGETS twolink EXPORT twolinkTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/twolink DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/twolink/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/twolink)
install(EXPORT twolinkTargets NAMESPACE twolink:: FILE twolinkTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/twolink)
configure_package_config_file(cmake/twolinkConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/twolinkConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/twolink)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/twolinkConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/twolinkConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/twolinkConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/twolink)
