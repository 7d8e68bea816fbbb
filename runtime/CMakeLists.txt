# The runtime never includes GiNaC: it links only the generated C ABI, Eigen and fmt.
foreach(part paper control)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
