# The case study of section 6 of the paper: library (used by the tests) and the
# dynreg-casestudy executable. Added from runtime/control/CMakeLists.txt.
add_library(dynreg_casestudy STATIC case_study.cpp outputs.cpp)
target_include_directories(dynreg_casestudy PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dynreg_casestudy PUBLIC dynreg_runtime PRIVATE yaml-cpp)
target_compile_options(dynreg_casestudy PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

add_executable(dynreg-casestudy main.cpp)
target_link_libraries(dynreg-casestudy PRIVATE dynreg_casestudy fmt::fmt)
install(TARGETS dynreg-casestudy RUNTIME DESTINATION bin)
