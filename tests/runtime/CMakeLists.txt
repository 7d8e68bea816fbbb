# Tests of the runtime (runtime/control, runtime/casestudy): components, simulator sanity,
# the paper's claims on the simulated case study, and fault handling (issue 7), on the SMART-3;
# the same claims and the new components on the Puma 560 and the iiwa (issue 11).
# Each binary runs each simulated case at most a few times and shares the results.
set(DYNREG_RUNTIME_TESTS test_runtime_components test_runtime_simulator test_runtime_casestudy test_runtime_faults
    test_runtime_arms)
foreach(t IN LISTS DYNREG_RUNTIME_TESTS)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE dynreg_casestudy dynreg_catch_main)
  target_compile_definitions(${t} PRIVATE DYNREG_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
  catch_discover_tests(${t} TEST_PREFIX "runtime/")
endforeach()
# The control step allocates nothing (its own malloc in front of glibc's; not with the sanitizers,
# which interpose the allocator themselves).
if(NOT DYNREG_SANITIZE)
  add_executable(test_runtime_allocation test_runtime_allocation.cpp)
  target_link_libraries(test_runtime_allocation PRIVATE dynreg_casestudy dynreg_catch_main)
  target_compile_definitions(test_runtime_allocation PRIVATE DYNREG_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
  catch_discover_tests(test_runtime_allocation TEST_PREFIX "runtime/")
endif()

# The oracle's DH kinematics and the robot files' data typed into tests/robots/robot_table.hpp.
target_include_directories(test_runtime_arms PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../robots)
# The observer's log test uses a robot with friction.
add_executable(test_momentum_observer test_momentum_observer.cpp)
target_link_libraries(test_momentum_observer PRIVATE dynreg_casestudy dynreg_catch_main dynreg_puma560_rotors)
target_compile_definitions(test_momentum_observer PRIVATE DYNREG_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
catch_discover_tests(test_momentum_observer TEST_PREFIX "runtime/")
target_link_libraries(test_runtime_arms PRIVATE dynreg_oracle dynreg_smart3 dynreg_puma560 dynreg_puma560_rotors
                      dynreg_puma560_mdh dynreg_stanford dynreg_scara dynreg_iiwa)

# The executable end to end: one case into a fresh directory, each shipped configuration, and
# usage and configuration errors.
add_test(NAME runtime/casestudy_cli_case_a
         COMMAND dynreg-casestudy --case a --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
add_test(NAME runtime/casestudy_cli_case_d
         COMMAND dynreg-casestudy --case d --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out_d)
add_test(NAME runtime/casestudy_cli_case_e
         COMMAND dynreg-casestudy --case e --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out_e)
foreach(robot puma560 iiwa)
  add_test(NAME runtime/casestudy_cli_${robot}_case_b
           COMMAND dynreg-casestudy --config ${CMAKE_CURRENT_SOURCE_DIR}/../../runtime/casestudy/configs/${robot}.yaml
                   --case b --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out_${robot})
endforeach()
# The control step, the simulator, the momentum observer (case (e)) and the outputs end to end:
# the sanitized smoke of .ci/run.
set_tests_properties(runtime/casestudy_cli_case_a runtime/casestudy_cli_case_e PROPERTIES LABELS smoke)
add_dependencies(dynreg-smoke dynreg-casestudy)
add_test(NAME runtime/casestudy_cli_rejects_unknown_case COMMAND dynreg-casestudy --case f --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad)
set_tests_properties(runtime/casestudy_cli_rejects_unknown_case PROPERTIES WILL_FAIL TRUE)
add_test(NAME runtime/casestudy_cli_rejects_missing_config
         COMMAND dynreg-casestudy --config ${CMAKE_CURRENT_BINARY_DIR}/no_such.yaml --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad)
set_tests_properties(runtime/casestudy_cli_rejects_missing_config PROPERTIES WILL_FAIL TRUE)
