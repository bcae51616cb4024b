find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(Boost 1.74 REQUIRED)
include(GoogleTest)

# One executable per test file; ctest lists every GoogleTest case.
function(twolink_add_test name)
  add_executable(${name} ${name}.cpp rc_default_seed.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE twolink::twolink GTest::gtest GTest::gmock GTest::gtest_main
                        rapidcheck_gtest rapidcheck)
  target_compile_definitions(${name} PRIVATE
    TWOLINK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    TWOLINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  twolink_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

twolink_add_test(test_arm)
twolink_add_test(test_spline)
twolink_add_test(test_spline_extrema)
twolink_add_test(test_scaling)
twolink_add_test(test_speed_fit)
twolink_add_test(test_paper_example)
target_link_libraries(test_paper_example PRIVATE twolink_io)
twolink_add_test(test_paper_reuse)
target_link_libraries(test_paper_reuse PRIVATE twolink_io)
# The knot-angle cache is internal (src/paper/knot_angles.hpp).
target_include_directories(test_paper_reuse PRIVATE ${PROJECT_SOURCE_DIR}/src)
twolink_add_test(test_properties)

twolink_add_test(test_lp)
# The LP is internal (src/optimal/lp.hpp).
target_include_directories(test_lp PRIVATE ${PROJECT_SOURCE_DIR}/src)

twolink_add_test(test_peak_search)
# The peak search is internal (src/peak_search.hpp) and uses Boost.Math.
target_include_directories(test_peak_search PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(test_peak_search PRIVATE Boost::headers)

twolink_add_test(test_optimal)
target_link_libraries(test_optimal PRIVATE twolink_io)

twolink_add_test(test_jerk)

twolink_add_test(test_payload_range)
target_link_libraries(test_payload_range PRIVATE twolink_io nlohmann_json::nlohmann_json)

twolink_add_test(test_jerk_limits)

twolink_add_test(test_jerk_corpus)
target_link_libraries(test_jerk_corpus PRIVATE twolink_io)

twolink_add_test(test_ipm support/counting_new.cpp)
# The interior point is internal (src/jerk/ipm.hpp).
target_include_directories(test_ipm PRIVATE ${PROJECT_SOURCE_DIR}/src)

twolink_add_test(test_dynamics)
# orocos_kdl (Debian) exports no imported target: its variables instead.
target_include_directories(test_dynamics SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(test_dynamics PRIVATE ${orocos_kdl_LIBRARIES} Boost::headers)
set_target_properties(test_dynamics PROPERTIES LINK_LIBRARIES_ONLY_TARGETS OFF)
twolink_add_test(test_dynamics_kdl)
target_include_directories(test_dynamics_kdl SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(test_dynamics_kdl PRIVATE ${orocos_kdl_LIBRARIES} Boost::headers)
set_target_properties(test_dynamics_kdl PROPERTIES LINK_LIBRARIES_ONLY_TARGETS OFF)

if(TWOLINK_BUILD_APP)
  twolink_add_test(test_cli)
  target_link_libraries(test_cli PRIVATE twolink_io nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_cli twolink_cli)

  twolink_add_test(test_moving_obstacles_cell)
  target_link_libraries(test_moving_obstacles_cell PRIVATE twolink_io nlohmann_json::nlohmann_json)
  target_compile_definitions(test_moving_obstacles_cell PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_moving_obstacles_cell twolink_cli)

  twolink_add_test(test_work_paths)
  target_link_libraries(test_work_paths PRIVATE twolink_io nlohmann_json::nlohmann_json)
  target_compile_definitions(test_work_paths PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_work_paths twolink_cli)

  twolink_add_test(test_cli_outputs)
  target_link_libraries(test_cli_outputs PRIVATE twolink_io nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli_outputs PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_cli_outputs twolink_cli)

  twolink_add_test(test_cli_robust)
  target_link_libraries(test_cli_robust PRIVATE twolink_io nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli_robust PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_cli_robust twolink_cli)

  twolink_add_test(test_plan_folder)
  target_link_libraries(test_plan_folder PRIVATE twolink_io nlohmann_json::nlohmann_json)

  twolink_add_test(test_plot)
  target_link_libraries(test_plot PRIVATE twolink_io nlohmann_json::nlohmann_json)
  target_compile_definitions(test_plot PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_plot twolink_cli)

  twolink_add_test(test_viewer)
  target_link_libraries(test_viewer PRIVATE twolink_io nlohmann_json::nlohmann_json)
  target_compile_definitions(test_viewer PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_viewer twolink_cli)

  # The viewer in a real headless Chromium (tests/browser, pytest with selenium): the
  # test skips, saying what is missing, without Chromium or selenium, and fails
  # instead where CI=true. Debian's selenium is installed for /usr/bin/python3.
  if(EXISTS /usr/bin/python3)
    set(TWOLINK_BROWSER_PYTHON /usr/bin/python3)
  else()
    find_program(TWOLINK_BROWSER_PYTHON python3)
  endif()
  if(TWOLINK_BROWSER_PYTHON)
    execute_process(COMMAND ${TWOLINK_BROWSER_PYTHON} -c "import pytest"
                    RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(TWOLINK_BROWSER_PYTHON AND _no_pytest EQUAL 0)
    add_test(NAME browser_viewer
             COMMAND ${TWOLINK_BROWSER_PYTHON} -m pytest -q -rs -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/browser)
    set_tests_properties(browser_viewer PROPERTIES
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;TWOLINK_CLI=$<TARGET_FILE:twolink_cli>;TWOLINK_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      SKIP_REGULAR_EXPRESSION "SKIPPED \\["
      TIMEOUT 300)
  else()
    message(STATUS "browser_viewer test not registered: no python3 with pytest")
  endif()

  twolink_add_test(test_plot_paper)
  target_link_libraries(test_plot_paper PRIVATE twolink_io nlohmann_json::nlohmann_json)
  target_compile_definitions(test_plot_paper PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_plot_paper twolink_cli)
endif()

# The messages of invalid input, on the parser and the library directly.
twolink_add_test(test_config)
target_link_libraries(test_config PRIVATE twolink_io)

# Allocation-free evaluation: a counting operator new replaced in this binary.
twolink_add_test(test_realtime support/counting_new.cpp)
target_link_libraries(test_realtime PRIVATE twolink_io)

twolink_add_test(test_io_robust)
target_link_libraries(test_io_robust PRIVATE twolink_io)

twolink_add_test(test_guards)
twolink_add_test(test_task)
target_link_libraries(test_task PRIVATE twolink_io)

if(TARGET twolink_io)
  twolink_add_test(test_joint_trajectory)
  target_link_libraries(test_joint_trajectory PRIVATE twolink_io ${TWOLINK_YAML_TARGET})
endif()

if(TWOLINK_BUILD_APP)
  twolink_add_test(test_cli_scripts)
  target_link_libraries(test_cli_scripts PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli_scripts PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_cli_scripts twolink_cli)
endif()

twolink_add_test(test_campaign)

twolink_add_test(test_regressions)
twolink_add_test(test_robust)
target_link_libraries(test_robust PRIVATE twolink_io)
target_link_libraries(test_regressions PRIVATE twolink_io)

# Each method's plan folder on the examples, against the files pinned in tests/golden/.
if(TARGET twolink_io)
  twolink_add_test(test_golden)
  target_link_libraries(test_golden PRIVATE twolink_io nlohmann_json::nlohmann_json)
endif()

if(TARGET twolink_io)
  # The ROS output for a real arm: names, joint conventions, bounded points, the goal.
  twolink_add_test(test_ros_output)
  target_link_libraries(test_ros_output PRIVATE twolink_io ${TWOLINK_YAML_TARGET})
endif()

if(TARGET twolink_io)
  # The tracking simulation (src/simulation/): integrator checks, saturation, payloads.
  twolink_add_test(test_simulation)
  target_link_libraries(test_simulation PRIVATE twolink_io)
endif()

if(TWOLINK_BUILD_APP)
  # `twolink check` and `twolink simulate` end to end.
  twolink_add_test(test_cli_arm)
  target_link_libraries(test_cli_arm PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli_arm PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_cli_arm twolink_cli)
endif()

# A method registered from outside the library, through the unchanged writers.
if(TARGET twolink_io)
  twolink_add_test(test_method_table)
  target_link_libraries(test_method_table PRIVATE twolink_io nlohmann_json::nlohmann_json)
endif()

# Every method against every limit kind, as the method table declares it.
twolink_add_test(test_limit_matrix)
twolink_add_test(test_program)
target_link_libraries(test_program PRIVATE twolink_io nlohmann_json::nlohmann_json)
twolink_add_test(test_program_blend)
twolink_add_test(test_jerk_moving_ends)
target_link_libraries(test_jerk_moving_ends PRIVATE twolink_io)
target_link_libraries(test_program_blend PRIVATE twolink_io nlohmann_json::nlohmann_json)

twolink_add_test(test_moving_obstacles)
# The s-t search is internal (src/optimal/st_speed.hpp); its tests make obstacles by hand.
target_include_directories(test_moving_obstacles PRIVATE ${PROJECT_SOURCE_DIR}/src)

twolink_add_test(test_cell)
target_link_libraries(test_cell PRIVATE twolink_io)
twolink_add_test(test_cell_plan)
if(TWOLINK_BUILD_APP)
  twolink_add_test(test_cli_cell)
  target_link_libraries(test_cli_cell PRIVATE twolink_io nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli_cell PRIVATE TWOLINK_CLI="$<TARGET_FILE:twolink_cli>")
  add_dependencies(test_cli_cell twolink_cli)
endif()
