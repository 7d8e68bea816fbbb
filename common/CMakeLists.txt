# common/: what several rooms of dynreg use and none of them owns.
#   dynreg_eigen_decompositions  the dynamic-size Eigen decompositions, compiled once
#                                (eigen_decompositions.hpp says why); no GiNaC, no robot.
add_library(dynreg_eigen_decompositions STATIC eigen_decompositions.cpp)
add_library(dynreg::eigen_decompositions ALIAS dynreg_eigen_decompositions)
target_include_directories(dynreg_eigen_decompositions PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dynreg_eigen_decompositions PUBLIC Eigen3::Eigen)
set_target_properties(dynreg_eigen_decompositions PROPERTIES POSITION_INDEPENDENT_CODE ON)
