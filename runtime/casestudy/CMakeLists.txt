# The case study of section 6 of the paper, on any generated robot: library (used by the tests)
# and the dynreg-casestudy executable. Added from runtime/control/CMakeLists.txt.

# The robot table: every robot of DYNREG_ROBOTS, picked by name in the configuration.
set(DYNREG_REGISTRY_INCLUDES "")
set(DYNREG_REGISTRY_ENTRIES "")
set(_registry_libs "")
foreach(robot IN LISTS DYNREG_ROBOTS)
  string(APPEND DYNREG_REGISTRY_INCLUDES "#include \"${robot}/${robot}.h\"\n")
  string(APPEND DYNREG_REGISTRY_ENTRIES "DYNREG_ROBOT_MODEL(${robot}), ")
  list(APPEND _registry_libs dynreg_${robot})
endforeach()
configure_file(robot_registry.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/robot_registry.cpp @ONLY)

# configs/smart3.yaml compiled in: the configuration used without --config.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/configs/smart3.yaml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/configs/smart3.yaml DYNREG_DEFAULT_CONFIG_TEXT)
configure_file(default_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp @ONLY)

add_library(dynreg_casestudy STATIC case_config.cpp case_study.cpp identified_start.cpp outputs.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/robot_registry.cpp ${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp)
target_include_directories(dynreg_casestudy PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dynreg_casestudy PUBLIC dynreg_runtime PRIVATE dynreg_checked_yaml yaml-cpp dynreg_identify ${_registry_libs})
target_compile_options(dynreg_casestudy PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

add_executable(dynreg-casestudy main.cpp)
target_link_libraries(dynreg-casestudy PRIVATE dynreg_casestudy fmt::fmt)
install(TARGETS dynreg-casestudy RUNTIME DESTINATION bin)
