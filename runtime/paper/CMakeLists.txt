# The paper's hand-written SMART-3 regressor (transcribed from the scan) and its errata.
# Plain C++17: no GiNaC, no generated code. See docs/errata.md.
add_library(dynreg_paper STATIC smart3_paper.cpp)
add_library(dynreg::paper ALIAS dynreg_paper)
target_include_directories(dynreg_paper PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<INSTALL_INTERFACE:include/dynreg>)
target_compile_features(dynreg_paper PUBLIC cxx_std_17)
set_target_properties(dynreg_paper PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(dynreg_paper PRIVATE -Wall -Wextra -Wpedantic)
endif()
