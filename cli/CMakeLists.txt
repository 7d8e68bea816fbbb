# The front ends over the generator, the loader and identification:
#   dynreg_identify_files  the robot-file side of identification (excite / simulate / identify),
#                          shared by the CLI and the Python package;
#   dynreg                 the command line: generate | info | convert | abi | excite | simulate | identify |
#                          identify-payload | observe.
add_library(dynreg_identify_files STATIC identify_files.cpp)
target_include_directories(dynreg_identify_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dynreg_identify_files PUBLIC dynreg_generator dynreg_loader dynreg_identify)

# dynreg_observe_files  the momentum observer over joint logs (dynreg observe), shared likewise.
add_library(dynreg_observe_files STATIC observe_files.cpp)
target_include_directories(dynreg_observe_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dynreg_observe_files PUBLIC dynreg_identify_files dynreg_runtime PRIVATE dynreg_json)

add_executable(dynreg main.cpp identify_cli.cpp)
target_link_libraries(dynreg PRIVATE dynreg_generator dynreg_loader dynreg_identify dynreg_identify_files dynreg_observe_files dynreg_output)
# Built as <build>/generator/dynreg, where README, bench/ and users' scripts have always run it.
set_target_properties(dynreg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/generator)
