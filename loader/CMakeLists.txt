# dynreg_loader: a robot file -> its generated code compiled into a cached shared library ->
# a RobotModel (common/abi/robot_model.hpp) taken with one dlsym. The public header has no GiNaC; the
# generator is linked privately.
add_library(dynreg_loader STATIC robot_loader.cpp)
add_library(dynreg::loader ALIAS dynreg_loader)
target_include_directories(dynreg_loader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dynreg_loader PRIVATE dynreg_generator dynreg_process PUBLIC dynreg_abi ${CMAKE_DL_LIBS})
# The compiler the generated code is built with at run time: the one that built dynreg.
target_compile_definitions(dynreg_loader PRIVATE DYNREG_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
target_compile_options(dynreg_loader PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
