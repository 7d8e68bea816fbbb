# Identification tests (issue 13): the identification library against closed forms and Monte
# Carlo, the loader, the simulated benchmark against the simulation's truth, and the CLI
# (excite -> simulate -> identify -> generate, bad-log corpus tests/bad-logs/, payloads and drive
# gains on simulated pairs).
# Loader caches go to the build tree, never to the user's home.
set(identify_cache ${CMAKE_CURRENT_BINARY_DIR}/cache)
add_executable(test_identify test_fourier.cpp test_csv.cpp test_filters.cpp test_least_squares.cpp test_consistency.cpp
               test_excitation.cpp test_benchmark.cpp)
target_link_libraries(test_identify PRIVATE dynreg_identify dynreg_generator dynreg_puma560_rotors dynreg_smart3
                      dynreg_oracle dynreg_catch_main)
target_include_directories(test_identify PRIVATE ${PROJECT_SOURCE_DIR}/generated)
target_compile_definitions(test_identify PRIVATE DYNREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_identify TEST_PREFIX "identify: ")

add_executable(test_loader test_loader.cpp)
set(robot_libs)
foreach(robot IN LISTS DYNREG_ROBOTS)
  list(APPEND robot_libs dynreg_${robot})
endforeach()
target_link_libraries(test_loader PRIVATE dynreg_loader ${robot_libs} dynreg_oracle Eigen3::Eigen dynreg_catch_main)
target_include_directories(test_loader PRIVATE ${PROJECT_SOURCE_DIR}/generated ${PROJECT_SOURCE_DIR}/tests/robots)
target_compile_definitions(test_loader PRIVATE DYNREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               DYNREG_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/loader-scratch")
catch_discover_tests(test_loader TEST_PREFIX "loader: ")

add_executable(dynreg-identify-benchmark benchmark_main.cpp)
target_link_libraries(dynreg-identify-benchmark PRIVATE dynreg_identify dynreg_loader dynreg_generator)

add_executable(test_cli test_cli.cpp test_payload.cpp test_observe.cpp)
target_link_libraries(test_cli PRIVATE dynreg_loader dynreg_smart3 dynreg_catch_main)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/generated)
target_compile_definitions(test_cli PRIVATE DYNREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DYNREG_EXE="$<TARGET_FILE:dynreg>"
                                            DYNREG_TEST_CACHE="${identify_cache}"
                                            DYNREG_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/cli-scratch")
add_dependencies(test_cli dynreg)
catch_discover_tests(test_cli TEST_PREFIX "identify-cli: ")
