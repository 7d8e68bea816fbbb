# Robustness tests (issue 7, generator part):
#  - the bad-robot corpus tests/bad-robots/ (format: tests/bad-robots/README.md), each case run
#    through the real `dynreg` binary: exact stderr, exit code, and an output directory left
#    exactly as it was; one ctest per case, "robustness: bad-robots/NN-name";
#  - the fuzz target tests/fuzz/fuzz_robot_loader.cpp without libFuzzer, on the inputs the fuzzer
#    found bugs with (tests/fuzz/regressions/), the shipped robots and the corpus, in-process (under
#    -DDYNREG_SANITIZE=ON, with ASan and UBSan).
# The fuzzer itself (clang, libFuzzer) is scripts/fuzz.sh, not part of ctest.
set(bad_robots ${PROJECT_SOURCE_DIR}/tests/bad-robots)
set(fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
# CLN keeps a few allocations until exit on purpose; without this, LeakSanitizer (sanitizer build)
# turns every run of a GiNaC program into a failure. Harmless without sanitizers.
set(robustness_env "LSAN_OPTIONS=suppressions=${fuzz_dir}/lsan.supp:print_suppressions=0")

add_executable(test_bad_robots test_bad_robots.cpp)
target_link_libraries(test_bad_robots PRIVATE Catch2::Catch2)
target_compile_definitions(test_bad_robots PRIVATE
  DYNREG_EXE="$<TARGET_FILE:dynreg>"
  DYNREG_BAD_ROBOTS_DIR="${bad_robots}"
  DYNREG_ROBUSTNESS_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(test_bad_robots dynreg)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(test_bad_robots PRIVATE -Wall -Wextra)
endif()

file(GLOB bad_robot_cases CONFIGURE_DEPENDS ${bad_robots}/*.expected)
set(robustness_tests)
foreach(expected IN LISTS bad_robot_cases)
  get_filename_component(case ${expected} NAME_WE)
  add_test(NAME "robustness: bad-robots/${case}" COMMAND test_bad_robots --case ${case})
  list(APPEND robustness_tests "robustness: bad-robots/${case}")
endforeach()
add_test(NAME "robustness: bad-robots corpus is complete"
         COMMAND test_bad_robots "bad-robot corpus: every case file has its expected message")
list(APPEND robustness_tests "robustness: bad-robots corpus is complete")

add_executable(fuzz_robot_loader_regress ${fuzz_dir}/fuzz_robot_loader.cpp ${fuzz_dir}/standalone_main.cpp)
target_link_libraries(fuzz_robot_loader_regress PRIVATE dynreg_generator)
file(GLOB fuzz_regressions CONFIGURE_DEPENDS ${fuzz_dir}/regressions/*)
if(fuzz_regressions)
  add_test(NAME "robustness: fuzz regressions" COMMAND fuzz_robot_loader_regress ${fuzz_regressions})
  list(APPEND robustness_tests "robustness: fuzz regressions")
endif()
file(GLOB loader_inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.yaml ${bad_robots}/*.yaml)
add_test(NAME "robustness: loader on robots and corpus" COMMAND fuzz_robot_loader_regress ${loader_inputs})
list(APPEND robustness_tests "robustness: loader on robots and corpus")

set_tests_properties(${robustness_tests} PROPERTIES ENVIRONMENT "${robustness_env}" TIMEOUT 600)
