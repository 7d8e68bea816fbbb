# The installed package, end to end: `cmake --install` of this build into a temporary prefix,
# examples/consumer configured and built against it (find_package(dynreg), dynreg_generate on
# the example's own robot file), its printed tau compared with a hand-computed 2-link planar
# formula (check_planar2.cpp); then the example's robot file is edited, the consumer rebuilt
# (it must regenerate) and checked again; and a C program is built with the pkg-config file of
# an installed robot.
add_executable(consumer_check_planar2 check_planar2.cpp)

set(consumer_flags "")
if(DYNREG_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
add_test(NAME "consumer: install, build examples/consumer against it, check tau and regeneration"
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCHECKER=$<TARGET_FILE:consumer_check_planar2>
                 -DPC_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/pkgconfig_check.c
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX=${CMAKE_CXX_COMPILER}
                 -DCC=${CMAKE_C_COMPILER}
                 -DEXTRA_FLAGS=${consumer_flags}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer_test.cmake)
set_tests_properties("consumer: install, build examples/consumer against it, check tau and regeneration"
                     PROPERTIES TIMEOUT 300)
