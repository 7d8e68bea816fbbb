# The generator: parse -> model -> derive -> reduce -> optimize -> emit, then the `dynreg` CLI.
add_library(dynreg_generator STATIC parse.cpp model.cpp derive.cpp derive_ne.cpp reduce.cpp optimize.cpp emit.cpp pipeline.cpp)
target_include_directories(dynreg_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dynreg_generator PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt)
target_compile_definitions(dynreg_generator PUBLIC DYNREG_VERSION="${PROJECT_VERSION}")

add_executable(dynreg main.cpp identify_cli.cpp)
target_link_libraries(dynreg PRIVATE dynreg_generator dynreg_loader dynreg_identify)
