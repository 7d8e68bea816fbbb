# The independent numeric oracle (header-only, no GiNaC) that other test areas link to check the
# generated code against, plus its own self-checks.
add_library(dynreg_oracle INTERFACE)
add_library(dynreg::oracle ALIAS dynreg_oracle)
target_include_directories(dynreg_oracle INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(dynreg_oracle INTERFACE cxx_std_17)

add_executable(test_oracle_selfcheck test_oracle_selfcheck.cpp)
target_link_libraries(test_oracle_selfcheck PRIVATE dynreg_oracle dynreg_catch_main)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(test_oracle_selfcheck PRIVATE -Wall -Wextra)
endif()
# Prefixed so that ctest -R "^oracle:" selects these and names cannot clash with other areas.
catch_discover_tests(test_oracle_selfcheck TEST_PREFIX "oracle: ")
