# Each area keeps its tests in its own folder with its own CMakeLists.txt.
# dynreg-smoke: what the tests labelled "smoke" need, and nothing else (the sanitized smoke of
# .ci/run builds only this target: CMakePresets.json "fuzz", test preset "smoke").
add_custom_target(dynreg-smoke)
# Catch2's main, once for all test executables (tests/catch_main.cpp).
add_library(dynreg_catch_main STATIC catch_main.cpp)
target_link_libraries(dynreg_catch_main PUBLIC Catch2::Catch2)
# Every test may use the dynamic-size decompositions compiled once (common/eigen_decompositions.hpp).
link_libraries(dynreg_eigen_decompositions)
foreach(area oracle generator paper runtime robustness fuzz consumer robots urdf identify python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
