# The `twolink` Python module: pybind11 bindings of the core and the I/O layer.
# ON when pybind11 and a Python with NumPy are found, quietly OFF otherwise.
find_package(Python 3.8 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python_FOUND AND Python_NumPy_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python_FOUND AND Python_NumPy_FOUND AND pybind11_FOUND)
  set(_twolink_python_default ON)
else()
  set(_twolink_python_default OFF)
endif()
option(TWOLINK_BUILD_PYTHON "Build the twolink Python module (needs pybind11, Python and NumPy)"
       ${_twolink_python_default})
if(NOT TWOLINK_BUILD_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "TWOLINK_BUILD_PYTHON needs pybind11 (pybind11-dev) and Python with NumPy")
endif()

# The package is assembled in the build folder (BUILD/python/twolink), so tests
# and examples run from there with PYTHONPATH=BUILD/python.
set(TWOLINK_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/twolink)
pybind11_add_module(twolink_python MODULE twolink_module.cpp bind_problem.cpp bind_io.cpp bind_result.cpp
                     bind_result_pieces.cpp bind_arm.cpp bind_task.cpp bind_program.cpp
                     bind_cell.cpp)
set_target_properties(twolink_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(twolink_python PROPERTIES
  OUTPUT_NAME _twolink
  LIBRARY_OUTPUT_DIRECTORY ${TWOLINK_PYTHON_PACKAGE_DIR})
target_link_libraries(twolink_python PRIVATE twolink_io twolink::twolink)
target_compile_options(twolink_python PRIVATE -Wall -Wextra)
set(_twolink_py_files __init__.py __init__.pyi py.typed sweep.py)
set(_twolink_py_outputs)
foreach(f IN LISTS _twolink_py_files)
  add_custom_command(OUTPUT ${TWOLINK_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/twolink/${f}
            ${TWOLINK_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/twolink/${f})
  list(APPEND _twolink_py_outputs ${TWOLINK_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(twolink_python_files ALL DEPENDS ${_twolink_py_outputs})
add_dependencies(twolink_python twolink_python_files)

# Install: into PREFIX/lib/pythonX.Y/dist-packages on Debian (on the system
# interpreter's sys.path for PREFIX = /usr/local; Python_SITEARCH belongs to dpkg),
# site-packages elsewhere.
if(EXISTS /etc/debian_version)
  set(_twolink_site dist-packages)
else()
  set(_twolink_site site-packages)
endif()
set(TWOLINK_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${_twolink_site}"
    CACHE STRING "Where the twolink Python package is installed (relative: under the prefix)")
install(TARGETS twolink_python LIBRARY DESTINATION ${TWOLINK_PYTHON_INSTALL_DIR}/twolink)
install(FILES ${_twolink_py_outputs} DESTINATION ${TWOLINK_PYTHON_INSTALL_DIR}/twolink)

# When `python3` on PATH is another interpreter of the same minor version (a pyenv
# shim, say), a .pth file in its site-packages points it at the installed package.
# That file lies outside the prefix, so it is written only for an install into the
# configured prefix (`cmake --install build`, no --prefix, no DESTDIR): an install
# into another prefix (a temporary one, a staging folder) touches nothing outside it,
# unless TWOLINK_PYTHON_PTH_ANY_PREFIX asks for the .pth anyway.
option(TWOLINK_PYTHON_PTH "On install into the configured prefix, add a .pth file for the python3 on PATH when it is another interpreter" ON)
option(TWOLINK_PYTHON_PTH_ANY_PREFIX "Write that .pth file for an install into any prefix too" OFF)
if(TWOLINK_PYTHON_PTH)
  install(CODE "
    set(_dir \"${TWOLINK_PYTHON_INSTALL_DIR}\")
    if(NOT IS_ABSOLUTE \"\${_dir}\")
      set(_dir \"\${CMAKE_INSTALL_PREFIX}/\${_dir}\")
    endif()
    get_filename_component(_prefix_now \"\${CMAKE_INSTALL_PREFIX}\" REALPATH)
    get_filename_component(_prefix_configured \"${CMAKE_INSTALL_PREFIX}\" REALPATH)
    set(_pth_wanted ${TWOLINK_PYTHON_PTH_ANY_PREFIX})
    if(_prefix_now STREQUAL _prefix_configured)
      set(_pth_wanted ON)
    endif()
    find_program(_path_python python3 NO_CACHE)
    if(NOT _pth_wanted)
      message(STATUS \"Not writing twolink.pth for python3 on PATH: \${CMAKE_INSTALL_PREFIX} is not the configured prefix ${CMAKE_INSTALL_PREFIX} (add its dist-packages to PYTHONPATH, or configure with -DTWOLINK_PYTHON_PTH_ANY_PREFIX=ON)\")
    elseif(_path_python AND \"\$ENV{DESTDIR}\" STREQUAL \"\")
      execute_process(COMMAND \"\${_path_python}\" -c
        \"import site, sys; print(sys.version_info[0], sys.version_info[1], site.getsitepackages()[0], sys.executable, sep=';')\"
        OUTPUT_VARIABLE _info OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc ERROR_QUIET)
      if(_rc EQUAL 0)
        list(GET _info 0 _major)
        list(GET _info 1 _minor)
        list(GET _info 2 _site)
        list(GET _info 3 _exe)
        get_filename_component(_exe_real \"\${_exe}\" REALPATH)
        get_filename_component(_own_real \"${Python_EXECUTABLE}\" REALPATH)
        if(NOT _exe_real STREQUAL _own_real AND _major EQUAL ${Python_VERSION_MAJOR}
           AND _minor EQUAL ${Python_VERSION_MINOR} AND NOT _site STREQUAL _dir)
          message(STATUS \"Installing: \${_site}/twolink.pth (for \${_exe})\")
          file(WRITE \"\${_site}/twolink.pth\" \"\${_dir}\\n\")
        endif()
      endif()
    endif()
  ")
endif()

if(TWOLINK_BUILD_TESTS)
  # Without the CLI (TWOLINK_BUILD_APP=OFF) the tests that run it are skipped, not failed.
  if(TARGET twolink_cli)
    set(_twolink_cli "$<TARGET_FILE:twolink_cli>")
  else()
    set(_twolink_cli "")
  endif()
  add_test(NAME python_tests
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};TWOLINK_CLI=${_twolink_cli};TWOLINK_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 600)
endif()

if(TWOLINK_BUILD_TESTS AND TWOLINK_PYTHON_PTH AND NOT TWOLINK_PYTHON_PTH_ANY_PREFIX)
  # An install into a temporary prefix writes nothing outside it (no .pth elsewhere).
  add_test(NAME install_touches_only_its_prefix
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/install_prefix.sh ${PROJECT_BINARY_DIR}
                   ${Python_VERSION_MAJOR} ${Python_VERSION_MINOR})
  # It installs the whole build: it must not run beside a test that builds or installs.
  set_tests_properties(install_touches_only_its_prefix PROPERTIES RUN_SERIAL ON TIMEOUT 300)
endif()
