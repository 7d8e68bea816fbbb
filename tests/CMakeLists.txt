# Each area keeps its tests in its own folder with its own CMakeLists.txt.
# dynreg-smoke: what the tests labelled "smoke" need, and nothing else (the sanitized smoke of
# .ci/run builds only this target: CMakePresets.json "fuzz", test preset "smoke").
add_custom_target(dynreg-smoke)
foreach(area oracle generator paper runtime robustness fuzz consumer robots urdf identify python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
