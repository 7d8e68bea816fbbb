# The Python package (issue 14), tested with pytest through ctest. Every test here shares one fresh
# cache per ctest run (fixture "python-cache"), seeded with the shipped robots.
if(NOT TARGET _dynreg)
  return()
endif()

# The C++ side of the comparisons: the checked-in generated code and the numeric oracle.
add_executable(dynreg-python-reference reference.cpp)
set(_python_robot_libs)
foreach(robot IN LISTS DYNREG_ROBOTS)
  list(APPEND _python_robot_libs dynreg_${robot})
endforeach()
target_link_libraries(dynreg-python-reference PRIVATE ${_python_robot_libs} dynreg_oracle Eigen3::Eigen)
target_include_directories(dynreg-python-reference PRIVATE ${PROJECT_SOURCE_DIR}/generated
                           ${PROJECT_SOURCE_DIR}/tests/robots)
target_link_libraries(dynreg-python-reference PRIVATE dynreg_abi)

# The shipped robots as the loader would build them, from the build's own compiled code: the
# loader's shim (loader/robot_loader.cpp, shim_source; test_cache.py compares the two) linked with
# libdynreg_<robot>. Seeded into the tests' cache, they spare every ctest run compiling the
# generated code a second time (a minute of the two cores' time, chain12 alone 15 s).
set(_python_seed ${CMAKE_CURRENT_BINARY_DIR}/seed)
foreach(robot IN LISTS DYNREG_ROBOTS)
  configure_file(loader_shim.cpp.in ${_python_seed}/${robot}/dynreg_loader_shim.cpp @ONLY)
  add_library(dynreg_python_seed_${robot} MODULE ${_python_seed}/${robot}/dynreg_loader_shim.cpp)
  target_include_directories(dynreg_python_seed_${robot} PRIVATE ${PROJECT_SOURCE_DIR}/generated/${robot})
  target_link_libraries(dynreg_python_seed_${robot} PRIVATE dynreg_${robot})
  set_target_properties(dynreg_python_seed_${robot} PROPERTIES PREFIX "" OUTPUT_NAME robot SUFFIX ".so"
                        LIBRARY_OUTPUT_DIRECTORY ${_python_seed}/${robot})
endforeach()

# XDG_CACHE_HOME of the tests: the loader's default cache is then <xdg>/dynreg, fresh and seeded.
set(_python_xdg ${CMAKE_CURRENT_BINARY_DIR}/xdg)
add_test(NAME "python: fresh cache"
         COMMAND ${CMAKE_COMMAND} -DCACHE=${_python_xdg}/dynreg -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DSEED_DIR=${_python_seed} -DVERSION=${PROJECT_VERSION} "-DROBOTS=${DYNREG_ROBOTS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/seed_cache.cmake)
set_tests_properties("python: fresh cache" PROPERTIES FIXTURES_SETUP python-cache)

string(REPLACE ";" "," _python_robots "${DYNREG_ROBOTS}")
set(_python_env
    PYTHONPATH=${CMAKE_BINARY_DIR}/python
    DYNREG_ROBOTS=${_python_robots}
    XDG_CACHE_HOME=${_python_xdg}
    DYNREG_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    DYNREG_REFERENCE=$<TARGET_FILE:dynreg-python-reference>
    DYNREG_EXE=$<TARGET_FILE:dynreg>
    DYNREG_BUILD_DIR=${CMAKE_BINARY_DIR}
    DYNREG_CMAKE=${CMAKE_COMMAND}
    DYNREG_TEST_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch)
foreach(suite api robots identify cache readme install)
  add_test(NAME "python: ${suite}"
           COMMAND ${DYNREG_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("python: ${suite}" PROPERTIES ENVIRONMENT "${_python_env}" FIXTURES_REQUIRED python-cache)
endforeach()

# bench/real_ur10e.sh's smoke run: on synthetic logs in the real UR10e files' format and faults
# (bench/real_ur10e_synthetic.py, through the Python package), the benchmark (-q: one held pose), the CLI's
# identify, identify-payload and --calibrate-drive-gains as the real run calls them; then
# bench/real_ur10e_observer.sh on the same logs (identify --robot-out, observe with leave-one-out),
# whose synthetic push_pose_1 has two pushes: two detections.
add_test(NAME "bench: real_ur10e.sh and real_ur10e_observer.sh on synthetic UR10e logs, smoke run"
         COMMAND sh -c "${DYNREG_PYTHON_EXECUTABLE} '${PROJECT_SOURCE_DIR}/bench/real_ur10e_synthetic.py' '${CMAKE_CURRENT_BINARY_DIR}/ur10e-synthetic' && '${PROJECT_SOURCE_DIR}/bench/real_ur10e.sh' '${CMAKE_CURRENT_BINARY_DIR}/ur10e-synthetic' -b '${CMAKE_BINARY_DIR}' -o '${CMAKE_CURRENT_BINARY_DIR}/ur10e-synthetic-out' -q > /dev/null && grep -q '^## drive gains' '${CMAKE_CURRENT_BINARY_DIR}/ur10e-synthetic-out/summary.md' && '${PROJECT_SOURCE_DIR}/bench/real_ur10e_observer.sh' '${CMAKE_CURRENT_BINARY_DIR}/ur10e-synthetic' -b '${CMAKE_BINARY_DIR}' -o '${CMAKE_CURRENT_BINARY_DIR}/ur10e-synthetic-observer' > /dev/null && grep -q 'push_pose_1, identified model: 2 detection(s)' '${CMAKE_CURRENT_BINARY_DIR}/ur10e-synthetic-observer/summary.md'")
set_tests_properties("bench: real_ur10e.sh and real_ur10e_observer.sh on synthetic UR10e logs, smoke run"
                     PROPERTIES ENVIRONMENT "${_python_env}" FIXTURES_REQUIRED python-cache)
