# The Python package (issue 14), tested with pytest through ctest. The robots are compiled once
# per ctest run into one fresh cache shared by every test here (fixture "python-cache").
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

# XDG_CACHE_HOME of the tests: the loader's default cache is then <xdg>/dynreg.
set(_python_xdg ${CMAKE_CURRENT_BINARY_DIR}/xdg)
add_test(NAME "python: fresh cache" COMMAND ${CMAKE_COMMAND} -E rm -rf ${_python_xdg})
set_tests_properties("python: fresh cache" PROPERTIES FIXTURES_SETUP python-cache)

set(_python_env
    PYTHONPATH=${CMAKE_BINARY_DIR}/python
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
