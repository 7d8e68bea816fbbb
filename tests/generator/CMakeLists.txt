# Generator tests: the generated code against the independent oracle, base-parameter checks,
# declared-set verification, determinism and the staleness of generated/.
string(REPLACE ";" "," robot_list "${DYNREG_ROBOTS}")
add_executable(test_generator test_abi.cpp test_generated_layout.cpp test_regressor_vs_oracle.cpp test_task_regressor.cpp test_base_parameters.cpp test_pipeline.cpp test_sincos.cpp test_stages.cpp test_urdf.cpp)
target_link_libraries(test_generator PRIVATE dynreg_abi dynreg_generator dynreg_oracle dynreg_smart3 dynreg_puma560 dynreg_ur10e Eigen3::Eigen dynreg_catch_main)
target_compile_definitions(test_generator PRIVATE DYNREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  DYNREG_ROBOT_LIST="${robot_list}")
catch_discover_tests(test_generator TEST_PREFIX "generator: ")

# The generated sine and cosine have a second path, four angles at once, when the generated code
# is compiled for AVX2: the same test against libm, with the generated code built that way, where
# the compiler and this machine can run it.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                      DYNREG_CAN_RUN_AVX2)
unset(CMAKE_REQUIRED_FLAGS)
if(DYNREG_CAN_RUN_AVX2)
  add_executable(test_sincos_avx2 test_sincos.cpp ${PROJECT_SOURCE_DIR}/generated/smart3/smart3.cpp
                                  ${PROJECT_SOURCE_DIR}/generated/puma560/puma560.cpp)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/generated/smart3/smart3.cpp ${PROJECT_SOURCE_DIR}/generated/puma560/puma560.cpp
                              PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  target_include_directories(test_sincos_avx2 PRIVATE ${PROJECT_SOURCE_DIR}/generated)
  target_link_libraries(test_sincos_avx2 PRIVATE dynreg_catch_main)
  catch_discover_tests(test_sincos_avx2 TEST_PREFIX "generator (AVX2 build): ")
endif()

# The generated code goes into users' controllers, whose builds often turn warnings into errors:
# every shipped robot's source and C header compile without a warning under -Wall -Wextra
# -Wpedantic -Wshadow with this compiler, and the AVX2 path with clang too where it is installed
# (a local d3 of the L D L^T once shadowed the DH constant d3; SCARA's gravity left q unused;
# clang found unused constants and the scalar sine unused under AVX2). Syntax only, about 25 s.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  find_program(DYNREG_CLANGXX NAMES clang++ clang++-14)
  set(_strict -fsyntax-only -Werror -Wall -Wextra -Wpedantic -Wshadow)
  set(_checks)
  foreach(robot IN LISTS DYNREG_ROBOTS)
    set(_src ${PROJECT_SOURCE_DIR}/generated/${robot}/${robot}.cpp)
    string(APPEND _checks "'${CMAKE_CXX_COMPILER}' -std=c++17 ${_strict} '${_src}' && "
                          "'${CMAKE_CXX_COMPILER}' -x c -std=c99 -Wstrict-prototypes ${_strict} "
                          "'${PROJECT_SOURCE_DIR}/generated/${robot}/${robot}.h' && ")
    if(DYNREG_CLANGXX)
      string(APPEND _checks "'${DYNREG_CLANGXX}' -std=c++17 -mavx2 -mfma ${_strict} '${_src}' && ")
    endif()
  endforeach()
  string(REPLACE ";" " " _checks "${_checks}")
  add_test(NAME "generator: generated code compiles without a warning (-Wall -Wextra -Wpedantic -Wshadow, C++17 and C99)"
           COMMAND sh -c "${_checks}true")
endif()
