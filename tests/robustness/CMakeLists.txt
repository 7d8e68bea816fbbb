# Robustness tests (issue 7, generator part):
#  - the bad-robot corpus tests/bad-robots/ (format: tests/bad-robots/README.md), each case run
#    through the real `dynreg` binary: exact stderr, exit code, and an output directory left
#    exactly as it was; one ctest per case, "robustness: bad-robots/NN-name";
#  - in sanitized builds, the generator end to end through the real binary on five robots, byte
#    for byte generated/, and that LeakSanitizer suppresses exactly CLN's one allocation.
# The fuzz targets (the readers on arbitrary bytes) are tests/fuzz. Labelled "smoke": what the
# sanitized smoke of .ci/run runs.
set(bad_robots ${PROJECT_SOURCE_DIR}/tests/bad-robots)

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

# In sanitized builds only (the release build's staleness test covers every robot already): the
# sanitized generator, built by GCC (preset sanitize) or clang (preset fuzz, the smoke of CI),
# on revolute, prismatic (stanford, scara) and rotor (puma560_rotors) robots.
set(generate_robots)
if(DYNREG_SANITIZE)
  set(generate_robots smart3 puma560 puma560_rotors stanford scara)
endif()
foreach(robot IN LISTS generate_robots)
  set(name "robustness: dynreg generate ${robot} gives generated/${robot}")
  add_test(NAME "${name}"
           COMMAND ${CMAKE_COMMAND} -DDYNREG=$<TARGET_FILE:dynreg> -DROBOT=${PROJECT_SOURCE_DIR}/robots/${robot}.yaml
                   -DEXPECTED=${PROJECT_SOURCE_DIR}/generated/${robot} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generate_${robot}
                   -DCHECK_SUPPRESSIONS=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_compare.cmake)
  list(APPEND robustness_tests "${name}")
endforeach()

set_tests_properties(${robustness_tests} PROPERTIES TIMEOUT 600 LABELS smoke)
add_dependencies(dynreg-smoke test_bad_robots dynreg)
