# The generator, in pipeline order: parse -> model -> derive -> reduce -> optimize -> emit ->
# write, then the `dynreg` CLI.
add_library(dynreg_generator STATIC
  input_error.cpp expression.cpp exact_frames.cpp physical_checks.cpp
  parse.cpp parse_yaml.cpp parse_urdf.cpp
  model.cpp
  program.cpp
  derive_motion.cpp derive_kinematics.cpp derive_regressor.cpp derive_rnea.cpp derive_crba.cpp derive_task.cpp derive.cpp
  reduce_modular.cpp reduce.cpp reduce_programs.cpp
  abi_table.cpp abi.cpp
  optimize.cpp
  emit_abi.cpp emit.cpp
  write.cpp
  robot_file_writer.cpp
  pipeline.cpp)
target_include_directories(dynreg_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
target_link_libraries(dynreg_generator PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt PRIVATE tinyxml2::tinyxml2 PkgConfig::NETTLE)
target_compile_definitions(dynreg_generator PUBLIC DYNREG_VERSION="${PROJECT_VERSION}")

# The robot-file side of identification, shared by the CLI and the Python package.
add_library(dynreg_identify_files STATIC identify_files.cpp)
target_include_directories(dynreg_identify_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dynreg_identify_files PUBLIC dynreg_generator dynreg_loader dynreg_identify)

add_executable(dynreg main.cpp identify_cli.cpp)
target_link_libraries(dynreg PRIVATE dynreg_generator dynreg_loader dynreg_identify dynreg_identify_files)
