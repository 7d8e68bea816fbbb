# Script of the consumer test (see CMakeLists.txt). Variables: BUILD_DIR, EXAMPLE_DIR, WORK_DIR,
# CHECKER, PC_SOURCE, GENERATOR, CXX, CC, EXTRA_FLAGS.
cmake_minimum_required(VERSION 3.25)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test: ${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(src "${WORK_DIR}/src")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# 1. Install this build into a temporary prefix.
run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f bin/dynreg lib/cmake/dynreg/dynregConfig.cmake lib/cmake/dynreg/DynregGenerate.cmake)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "consumer test: ${f} was not installed")
  endif()
endforeach()

# 2. A copy of the example (so that its robot file can be edited), configured and built against
#    the installed package only.
file(COPY "${EXAMPLE_DIR}/" DESTINATION "${src}")
set(flags "")
if(EXTRA_FLAGS)
  set(flags "-DCMAKE_CXX_FLAGS=${EXTRA_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}")
endif()
run("configure examples/consumer" ${CMAKE_COMMAND} -S "${src}" -B "${build}" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${CXX}" ${flags})
run("build examples/consumer" ${CMAKE_COMMAND} --build "${build}" -j2)

# 3. Its tau against the hand formula.
run("run consumer" "${build}/consumer")
message(STATUS "consumer output:\n${last_output}")
file(WRITE "${WORK_DIR}/output1.txt" "${last_output}")
run("check tau" "${CHECKER}" "${WORK_DIR}/output1.txt")
message(STATUS "${last_output}")

# 4. Edit the robot file (m2: 1.5 -> 2.5): the build must regenerate the code.
file(READ "${src}/planar2.yaml" yaml)
string(REPLACE "mass: 1.5," "mass: 2.5," edited "${yaml}")
if(edited STREQUAL yaml)
  message(FATAL_ERROR "consumer test: could not edit m2 in planar2.yaml")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
file(WRITE "${src}/planar2.yaml" "${edited}")
run("rebuild examples/consumer" ${CMAKE_COMMAND} --build "${build}" -j2)
run("run consumer after the edit" "${build}/consumer")
file(WRITE "${WORK_DIR}/output2.txt" "${last_output}")
run("check tau after the edit (m2 = 2.5)" "${CHECKER}" "${WORK_DIR}/output2.txt" --m2 2.5)
message(STATUS "after editing m2 in planar2.yaml:\n${last_output}")

# 5. pkg-config file of an installed robot, for a C program outside CMake.
find_program(PKG_CONFIG pkg-config)
if(PKG_CONFIG AND CC)
  set(ENV{PKG_CONFIG_PATH} "")
  file(GLOB pcdir LIST_DIRECTORIES true "${prefix}/lib*/pkgconfig" "${prefix}/lib/*/pkgconfig")
  string(REPLACE ";" ":" pcdir "${pcdir}")
  set(ENV{PKG_CONFIG_LIBDIR} "${pcdir}")
  run("pkg-config dynreg-puma560" "${PKG_CONFIG}" --cflags --libs dynreg-puma560)
  string(STRIP "${last_output}" pcflags)
  separate_arguments(pcflags UNIX_COMMAND "${pcflags}")
  separate_arguments(cflags UNIX_COMMAND "${EXTRA_FLAGS}")
  run("compile a C program with pkg-config's flags" "${CC}" -std=c99 "${PC_SOURCE}" ${pcflags} ${cflags}
      -o "${WORK_DIR}/pkgconfig_check")
  run("run the pkg-config C program" "${WORK_DIR}/pkgconfig_check")
  if(NOT last_output MATCHES "^puma560 6 [0-9]+ ")
    message(FATAL_ERROR "consumer test: unexpected output of the pkg-config C program: ${last_output}")
  endif()
  message(STATUS "pkg-config C program: ${last_output}")
else()
  message(STATUS "pkg-config or a C compiler not found: pkg-config check skipped")
endif()
message(STATUS "consumer test passed")
