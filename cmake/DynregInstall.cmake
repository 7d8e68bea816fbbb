# Installation and the CMake package of dynreg (included from the top-level CMakeLists.txt).
#
# `cmake --install <build> [--prefix P]` installs:
#   bin/dynreg                                   the generator (command line)
#   lib/libdynreg_<robot>.a                      one library per robot in DYNREG_ROBOTS (C ABI)
#   include/dynreg/generated/<robot>/<robot>.h   its C header, <robot>.hpp the Eigen layer
#   share/dynreg/robots/<robot>.yaml             the robot file it was generated from
#   lib/libdynreg_runtime.a, include/dynreg/runtime/...   the runtime (controller), if built,
#   lib/libdynreg_eigen_decompositions.a                   with the Eigen decompositions it links
#   lib/libdynreg_paper.a, include/dynreg/paper/...       the paper's SMART-3 regressor, if built
#   lib/cmake/dynreg/                            dynregConfig.cmake: find_package(dynreg CONFIG)
#   lib/pkgconfig/dynreg-<robot>.pc              pkg-config file of each robot library (C ABI)
#
# Imported targets: dynreg::dynreg (the generator executable), dynreg::<robot> for each shipped
# robot, dynreg::runtime and dynreg::paper (when installed); and the function
# dynreg_generate(TARGET <name> ROBOT <file.yaml>) (cmake/DynregGenerate.cmake).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(DYNREG_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/dynreg" CACHE STRING
    "Where dynregConfig.cmake is installed, relative to the prefix")
set(DYNREG_INSTALL_INCLUDEDIR "include/dynreg")  # fixed: the targets' INSTALL_INTERFACE uses it

# The generator.
if(TARGET dynreg)
  set_target_properties(dynreg PROPERTIES EXPORT_NAME dynreg)
  install(TARGETS dynreg EXPORT dynregTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The generated robots.
set(_dynreg_installed_robots "")
foreach(robot IN LISTS DYNREG_ROBOTS)
  if(NOT TARGET dynreg_${robot})
    continue()
  endif()
  set_target_properties(dynreg_${robot} PROPERTIES EXPORT_NAME ${robot})
  install(TARGETS dynreg_${robot} EXPORT dynregTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(GLOB _robot_headers ${PROJECT_SOURCE_DIR}/generated/${robot}/*.h ${PROJECT_SOURCE_DIR}/generated/${robot}/*.hpp)
  install(FILES ${_robot_headers} DESTINATION ${DYNREG_INSTALL_INCLUDEDIR}/generated/${robot})
  if(EXISTS ${PROJECT_SOURCE_DIR}/robots/${robot}.yaml)
    install(FILES ${PROJECT_SOURCE_DIR}/robots/${robot}.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/dynreg/robots)
  endif()
  list(APPEND _dynreg_installed_robots ${robot})

  # pkg-config, relocatable: the prefix is found from the .pc file's own place.
  set(_pc_dir "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
  file(RELATIVE_PATH _pc_to_prefix "/prefix/${_pc_dir}" "/prefix")
  set(DYNREG_PC_ROBOT ${robot})
  set(DYNREG_PC_PREFIX "\${pcfiledir}/${_pc_to_prefix}")
  set(DYNREG_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(DYNREG_PC_INCLUDEDIR "\${prefix}/${DYNREG_INSTALL_INCLUDEDIR}/generated")
  configure_file(${CMAKE_CURRENT_LIST_DIR}/dynreg-robot.pc.in ${CMAKE_BINARY_DIR}/pkgconfig/dynreg-${robot}.pc @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/pkgconfig/dynreg-${robot}.pc DESTINATION ${_pc_dir})
endforeach()

# The runtime (controller), when it is part of the build. Its headers are included as
# "robot_model.hpp" and "control/<name>.hpp" (runtime/ is its include root).
set(DYNREG_HAS_RUNTIME OFF)
if(TARGET dynreg_runtime)
  set(DYNREG_HAS_RUNTIME ON)
  set_target_properties(dynreg_runtime PROPERTIES EXPORT_NAME runtime)
  install(TARGETS dynreg_runtime EXPORT dynregTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${DYNREG_INSTALL_INCLUDEDIR}/runtime)
  set_target_properties(dynreg_abi PROPERTIES EXPORT_NAME abi)
  install(TARGETS dynreg_abi EXPORT dynregTargets)
  install(FILES ${PROJECT_SOURCE_DIR}/common/abi/robot_model.hpp ${PROJECT_SOURCE_DIR}/common/abi/dynreg_robot_model.h
          DESTINATION ${DYNREG_INSTALL_INCLUDEDIR}/runtime)
  # Its dynamic-size Eigen decompositions, compiled once (common/eigen_decompositions.hpp): the
  # library only, which the runtime links; the header is not installed (a user's file compiled
  # with other instruction-set flags would share instantiations built with different alignment).
  set_target_properties(dynreg_eigen_decompositions PROPERTIES EXPORT_NAME eigen_decompositions)
  install(TARGETS dynreg_eigen_decompositions EXPORT dynregTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/control/ DESTINATION ${DYNREG_INSTALL_INCLUDEDIR}/runtime/control
          FILES_MATCHING PATTERN "*.hpp")
endif()
set(DYNREG_HAS_PAPER OFF)
if(TARGET dynreg_paper)
  set(DYNREG_HAS_PAPER ON)
  set_target_properties(dynreg_paper PROPERTIES EXPORT_NAME paper)
  install(TARGETS dynreg_paper EXPORT dynregTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/runtime/paper/smart3_paper.hpp DESTINATION ${DYNREG_INSTALL_INCLUDEDIR}/paper)
endif()

# The CMake package.
install(EXPORT dynregTargets NAMESPACE dynreg:: DESTINATION ${DYNREG_INSTALL_CMAKEDIR})
set(DYNREG_PACKAGE_ROBOTS "${_dynreg_installed_robots}")
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/dynregConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/cmake/dynregConfig.cmake
                              INSTALL_DESTINATION ${DYNREG_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/dynregConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/dynregConfig.cmake ${CMAKE_BINARY_DIR}/cmake/dynregConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/DynregGenerate.cmake
        DESTINATION ${DYNREG_INSTALL_CMAKEDIR})
