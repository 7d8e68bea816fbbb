# The Python package `dynreg` (issue 14): a pybind11 module over the loader (robot file ->
# compiled, cached robot.so -> RobotModel), the generator pipeline (info, generate) and
# identification (excite, simulate, identify).
#
# Build tree:   <build>/python/dynreg/{__init__.py,_dynreg*.so,_dynreg.pyi,py.typed}
#               (PYTHONPATH=<build>/python python3 -c 'import dynreg')
# Install tree: <prefix>/lib/python3/dist-packages/dynreg (Debian's layout)

# The interpreter the module is built for must have NumPy. Where python3 on PATH has none (a
# pyenv shim, a bare venv), fall back to the system's /usr/bin/python3 (Debian: python3-numpy).
if(NOT Python3_EXECUTABLE)
  find_program(_dynreg_path_python NAMES python3 NO_CACHE)
  foreach(_candidate IN ITEMS "${_dynreg_path_python}" /usr/bin/python3)
    if(_candidate AND EXISTS "${_candidate}")
      execute_process(COMMAND "${_candidate}" -c "import numpy" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(Python3_EXECUTABLE "${_candidate}" CACHE FILEPATH "Python interpreter of the dynreg module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG REQUIRED)

# The static libraries the module links must be position independent.
set_target_properties(dynreg_generator dynreg_loader dynreg_identify dynreg_identify_files dynreg_observe_files dynreg_runtime
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(DYNREG_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/dynreg)
# NO_EXTRAS: no link-time optimization (minutes of link for nothing: the hot loops are in the
# generated code, compiled by the loader).
pybind11_add_module(_dynreg MODULE NO_EXTRAS src/module.cpp src/robot.cpp src/arrays.cpp src/info.cpp src/identify.cpp)
target_link_libraries(_dynreg PRIVATE dynreg_loader dynreg_generator dynreg_identify_files dynreg_observe_files dynreg_output)

# The C ABI's methods and their stubs, printed from the generator's ABI table at build time.
set(_abi_dir ${CMAKE_CURRENT_BINARY_DIR}/abi)
add_custom_command(OUTPUT ${_abi_dir}/abi_bindings.inc
                   COMMAND dynreg abi --python-bindings -o ${_abi_dir}/abi_bindings.inc
                   DEPENDS dynreg COMMENT "Printing the Python methods of the C ABI" VERBATIM)
add_custom_command(OUTPUT ${DYNREG_PYTHON_DIR}/_dynreg.pyi
                   COMMAND dynreg abi --python-stubs ${CMAKE_CURRENT_SOURCE_DIR}/dynreg/_dynreg.pyi.in -o ${DYNREG_PYTHON_DIR}/_dynreg.pyi
                   DEPENDS dynreg ${CMAKE_CURRENT_SOURCE_DIR}/dynreg/_dynreg.pyi.in COMMENT "Printing _dynreg.pyi" VERBATIM)
target_sources(_dynreg PRIVATE ${_abi_dir}/abi_bindings.inc ${DYNREG_PYTHON_DIR}/_dynreg.pyi)
target_include_directories(_dynreg PRIVATE ${_abi_dir})
target_compile_options(_dynreg PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
# Default visibility, not pybind11's hidden: GiNaC hashes an object with the address of its
# class's type_info name, so the template instances of GiNaC classes (container<std::list>, ...)
# this module shares with libginac.so must be the same symbols; hidden copies give the same
# expression two hashes and the generator loses track of its symbols ("no value for w2_y").
# pybind11's own namespace stays hidden by its attributes.
set_target_properties(_dynreg PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DYNREG_PYTHON_DIR}
                      CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF)

# The pure-Python part, copied next to the module (configure_file re-copies it whenever it
# changes); the stubs are printed there (above).
set(DYNREG_PYTHON_FILES __init__.py py.typed)
foreach(f IN LISTS DYNREG_PYTHON_FILES)
  configure_file(dynreg/${f} ${DYNREG_PYTHON_DIR}/${f} COPYONLY)
endforeach()

set(DYNREG_INSTALL_PYTHONDIR "lib/python3/dist-packages/dynreg" CACHE STRING
    "Where the Python package is installed, relative to the prefix (Debian's layout)")
# (Component "python": also `cmake --install build --component python` alone.)
install(TARGETS _dynreg LIBRARY DESTINATION ${DYNREG_INSTALL_PYTHONDIR} COMPONENT python)
list(TRANSFORM DYNREG_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/dynreg/)
install(FILES ${DYNREG_PYTHON_FILES} ${DYNREG_PYTHON_DIR}/_dynreg.pyi DESTINATION ${DYNREG_INSTALL_PYTHONDIR} COMPONENT python)

# For tests/python/ (another directory scope): the interpreter the module was built for.
set(DYNREG_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "Python interpreter of the dynreg module")
