# dynreg_runtime: the adaptive force/position controller of the paper (eqs. (10)-(12), (31)-(36)),
# the contact simulator and the trajectory generator. Generic over a RobotModel (the generated
# C ABI); it links no robot: the case study and the tests link the robots they use. Never
# includes GiNaC.
add_library(dynreg_runtime STATIC
  manipulator.cpp
  rigid_body.cpp
  trapezoidal_segment.cpp
  segment_chain.cpp
  gains.cpp
  task_frame.cpp
  task_point.cpp
  orientation_error.cpp
  redundancy.cpp
  reference_velocity.cpp
  force_position_controller.cpp
  task_space.cpp
  lyapunov.cpp
  contact_simulator.cpp
  joint_friction.cpp
  momentum_observer.cpp
  signal_monitor.cpp
  closed_loop.cpp)
add_library(dynreg::runtime ALIAS dynreg_runtime)
# Headers are included as "control/<name>.hpp" (runtime/) and "robot_model.hpp" (common/abi/).
target_include_directories(dynreg_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(dynreg_runtime PUBLIC dynreg_abi Eigen3::Eigen fmt::fmt PRIVATE dynreg_eigen_decompositions)
target_compile_options(dynreg_runtime PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# The case study of section 6 (library + dynreg-casestudy executable) lives in runtime/casestudy.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../casestudy ${CMAKE_CURRENT_BINARY_DIR}/../casestudy)
