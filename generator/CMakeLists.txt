# The generator, one folder per pipeline stage, in pipeline order:
#   parse -> model -> derive -> reduce -> abi -> optimize -> emit (and write);
# pipeline.cpp runs them all. The `dynreg` command line lives in cli/. A stage includes only the
# stages before it and the two declarations every stage may read: abi_table/ (the C ABI, declared
# once) and program/ (the straight-line program type).
set(_stages abi_table program parse model derive reduce abi optimize emit)
add_library(dynreg_generator STATIC
  abi_table/abi_table.cpp program/program.cpp
  parse/expression.cpp parse/exact_frames.cpp parse/physical_checks.cpp
  parse/parse.cpp parse/parse_yaml.cpp parse/parse_urdf.cpp parse/robot_file_writer.cpp
  model/model.cpp
  derive/derive_motion.cpp derive/derive_kinematics.cpp derive/derive_regressor.cpp derive/derive_rnea.cpp
  derive/derive_crba.cpp derive/derive_task.cpp derive/derive.cpp
  reduce/reduce_modular.cpp reduce/reduce.cpp reduce/reduce_programs.cpp
  abi/abi.cpp
  optimize/optimize.cpp
  emit/emit_abi.cpp emit/emit.cpp emit/write.cpp
  pipeline.cpp)
list(TRANSFORM _stages PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
target_include_directories(dynreg_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${_stages})
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
target_link_libraries(dynreg_generator PUBLIC dynreg_abi dynreg_checked_yaml dynreg_exact PkgConfig::GINAC yaml-cpp fmt::fmt PRIVATE tinyxml2::tinyxml2 PkgConfig::NETTLE dynreg_output)
target_compile_definitions(dynreg_generator PUBLIC DYNREG_VERSION="${PROJECT_VERSION}")
