# Tests of the runtime (runtime/control, runtime/casestudy): components, simulator sanity,
# the paper's claims on the simulated case study, and fault handling (issue 7).
# Each binary runs each simulated case at most a few times and shares the results.
set(DYNREG_RUNTIME_TESTS test_runtime_components test_runtime_simulator test_runtime_casestudy test_runtime_faults)
foreach(t IN LISTS DYNREG_RUNTIME_TESTS)
  add_executable(${t} ${t}.cpp catch_main.cpp)
  target_link_libraries(${t} PRIVATE dynreg_casestudy Catch2::Catch2)
  target_compile_definitions(${t} PRIVATE DYNREG_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
  catch_discover_tests(${t} TEST_PREFIX "runtime/")
endforeach()

# The executable end to end: one case into a fresh directory, and a usage error.
add_test(NAME runtime/casestudy_cli_case_a
         COMMAND dynreg-casestudy --case a --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
add_test(NAME runtime/casestudy_cli_rejects_unknown_case COMMAND dynreg-casestudy --case d --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad)
set_tests_properties(runtime/casestudy_cli_rejects_unknown_case PROPERTIES WILL_FAIL TRUE)
