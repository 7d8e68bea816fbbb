# The URDF robots (robots/*.urdf) through the whole path, generated at build time by
# dynreg_generate: against Orocos KDL built from the same file by kdl_parser (an independent URDF
# reader and independent dynamics), base-parameter counts against the numeric rank, joint limits
# against urdfdom's reading, and the URDF SMART-3 and Puma 560 against their DH files.
find_package(orocos_kdl QUIET)
find_library(KDL_PARSER_LIBRARY kdl_parser)
find_library(URDFDOM_MODEL_LIBRARY urdfdom_model)
if(NOT orocos_kdl_FOUND OR NOT KDL_PARSER_LIBRARY OR NOT URDFDOM_MODEL_LIBRARY OR NOT TARGET dynreg_smart3 OR NOT TARGET dynreg_puma560)
  message(STATUS "tests/urdf: KDL, kdl_parser (libkdl-parser-dev), urdfdom or the DH robots missing: URDF tests skipped")
  return()
endif()
include(${PROJECT_SOURCE_DIR}/cmake/DynregGenerate.cmake)
set(urdf_robots smart3 puma560 ur5 panda iiwa14)
set(urdf_libs)
foreach(r IN LISTS urdf_robots)
  dynreg_generate(TARGET dynreg_urdf_${r} ROBOT ${PROJECT_SOURCE_DIR}/robots/${r}.urdf)
  list(APPEND urdf_libs dynreg_urdf_${r})
endforeach()
add_executable(test_urdf test_urdf_kdl.cpp)
target_include_directories(test_urdf PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/generated)
target_link_libraries(test_urdf PRIVATE ${urdf_libs} dynreg_smart3 dynreg_puma560 ${KDL_PARSER_LIBRARY}
                                        ${URDFDOM_MODEL_LIBRARY} ${orocos_kdl_LIBRARIES} Eigen3::Eigen dynreg_catch_main)
target_compile_definitions(test_urdf PRIVATE DYNREG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_urdf TEST_PREFIX "urdf: ")
