# common/: what several rooms of dynreg use and none of them owns.
#   dynreg_process               running another program without a shell, its output in a log
#                                (the loader's compiler, identify's gnuplot).
#   dynreg_eigen_decompositions  the dynamic-size Eigen decompositions, compiled once
#                                (eigen_decompositions.hpp says why); no GiNaC, no robot.
#   dynreg_input                 bad input: file:line:column, quoting, "did you mean" (input/).
#   dynreg_checked_yaml          the checked-YAML core of every YAML reader (yaml/): positions,
#                                node kinds, a mapping's keys against the allowed ones.
#   dynreg_output                the directories an output needs, made and undone unless kept
#                                (output/), for the generator's writer and the commands.
#   dynreg_json                  JSON text of numbers, strings and arrays (json/), for the files
#                                identification and the observer write.
#   dynreg_exact (header only)   an exact GiNaC value's text and double (exact/), for the
#                                generator's side; the runtime never includes it.
add_library(dynreg_eigen_decompositions STATIC eigen_decompositions.cpp)
add_library(dynreg::eigen_decompositions ALIAS dynreg_eigen_decompositions)
target_include_directories(dynreg_eigen_decompositions PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dynreg_eigen_decompositions PUBLIC Eigen3::Eigen)
set_target_properties(dynreg_eigen_decompositions PROPERTIES POSITION_INDEPENDENT_CODE ON)

# dynreg_abi (header only): a generated robot as the runtime, identification, the loader and the
# Python package see it, RobotModel (abi/robot_model.hpp) = the struct dynreg_robot_model that
# every generated robot fills, printed from the generator's ABI table into
# abi/dynreg_robot_model.h (checked in; the generator's staleness test compares it).
add_library(dynreg_abi INTERFACE)
add_library(dynreg::abi ALIAS dynreg_abi)
target_include_directories(dynreg_abi INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/abi>
                                                $<INSTALL_INTERFACE:include/dynreg/runtime>)

add_library(dynreg_input STATIC input/input_error.cpp)
target_include_directories(dynreg_input PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/input>)
set_target_properties(dynreg_input PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(dynreg_output STATIC output/made_directories.cpp)
target_include_directories(dynreg_output PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/output>)
set_target_properties(dynreg_output PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(dynreg_json STATIC json/json_text.cpp)
target_include_directories(dynreg_json PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/json>)
target_link_libraries(dynreg_json PUBLIC Eigen3::Eigen)
set_target_properties(dynreg_json PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(dynreg_checked_yaml STATIC yaml/checked_yaml.cpp)
target_include_directories(dynreg_checked_yaml PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/yaml>)
target_link_libraries(dynreg_checked_yaml PUBLIC dynreg_input yaml-cpp)
set_target_properties(dynreg_checked_yaml PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(dynreg_exact INTERFACE)
target_include_directories(dynreg_exact INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/exact>)

add_library(dynreg_process STATIC process.cpp)
target_include_directories(dynreg_process PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
set_target_properties(dynreg_process PROPERTIES POSITION_INDEPENDENT_CODE ON)
