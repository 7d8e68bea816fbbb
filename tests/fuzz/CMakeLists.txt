# The fuzz targets, one reader each, built from the product's own library targets:
#   fuzz_robot_yaml  the YAML robot reader (dynreg_generator)
#   fuzz_robot_urdf  the URDF reader       (dynreg_generator)
#   fuzz_csv_log     the CSV log reader    (dynreg_identify)
# Two builds of each from the same source:
#   <target>_regress  with standalone_main.cpp (any compiler): ctest runs it on the seeds and the
#                     kept findings ("fuzz: <target> on seeds and findings"), sanitized in the
#                     sanitize and fuzz presets;
#   <target>          with DYNREG_FUZZ (clang, libFuzzer, with the sanitizers): a short fuzzing
#                     run from the seeds in ctest ("fuzz: <target> smoke", -seed=1; findings in
#                     build-fuzz/tests/fuzz/artifacts/); scripts/fuzz.sh runs any of them for as
#                     long as asked.
# Seeds: robots/ and the bad-robot corpus for the robot readers, the bad-log corpus and
# tests/fuzz/seeds/csv for the log reader; findings: tests/fuzz/regressions/<kind>/.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(src ${PROJECT_SOURCE_DIR})
file(GLOB seeds_yaml CONFIGURE_DEPENDS ${src}/robots/*.yaml ${src}/tests/bad-robots/*.yaml ${fuzz_dir}/regressions/yaml/*)
file(GLOB seeds_urdf CONFIGURE_DEPENDS ${src}/robots/*.urdf ${src}/tests/bad-robots/*.urdf ${fuzz_dir}/regressions/urdf/*)
file(GLOB seeds_csv CONFIGURE_DEPENDS ${src}/tests/bad-logs/*.csv ${fuzz_dir}/seeds/csv/* ${fuzz_dir}/regressions/csv/*)

set(DYNREG_FUZZ_SMOKE_SECONDS 20 CACHE STRING "Seconds of fuzzing per target in the ctest smoke (DYNREG_FUZZ)")

function(dynreg_fuzz_target name kind library dict)
  add_executable(${name}_regress ${name}.cpp standalone_main.cpp)
  target_link_libraries(${name}_regress PRIVATE ${library})
  add_test(NAME "fuzz: ${name} on seeds and findings" COMMAND ${name}_regress ${seeds_${kind}})
  set_tests_properties("fuzz: ${name} on seeds and findings" PROPERTIES TIMEOUT 600 LABELS "fuzz;smoke")
  if(DYNREG_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${library})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    # libFuzzer reads seeds from directories: one of copies, each refreshed (configure_file) when
    # its source changes, prefixed with its folder so that no two share a name.
    set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds/${kind})
    file(REMOVE_RECURSE ${seed_dir})
    foreach(seed IN LISTS seeds_${kind})
      get_filename_component(seed_file ${seed} NAME)
      get_filename_component(folder ${seed} DIRECTORY)
      get_filename_component(folder ${folder} NAME)
      configure_file(${seed} ${seed_dir}/${folder}-${seed_file} COPYONLY)
    endforeach()
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/smoke-corpus/${kind})
    file(MAKE_DIRECTORY ${corpus} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
    add_test(NAME "fuzz: ${name} smoke"
             COMMAND ${name} -seed=1 -max_total_time=${DYNREG_FUZZ_SMOKE_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -max_len=8192 -dict=${fuzz_dir}/${dict}
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/ ${corpus} ${seed_dir})
    set_tests_properties("fuzz: ${name} smoke" PROPERTIES TIMEOUT 300 LABELS "fuzz;smoke")
    add_dependencies(dynreg-smoke ${name})
  endif()
  add_dependencies(dynreg-smoke ${name}_regress)
endfunction()

dynreg_fuzz_target(fuzz_robot_yaml yaml dynreg_generator robot_yaml.dict)
dynreg_fuzz_target(fuzz_robot_urdf urdf dynreg_generator robot_urdf.dict)
dynreg_fuzz_target(fuzz_csv_log csv dynreg_identify csv_log.dict)
