# cmake -DCACHE=<xdg>/dynreg -DSOURCE_DIR=... -DSEED_DIR=... -DVERSION=... -DROBOTS="a;b" -P seed_cache.cmake
#
# The Python tests' cache, fresh, holding each shipped robot as dynreg.load() leaves it: the entry
# <SHA-256 of robots/<robot>.yaml>-<version>/ with robot.so and src/ (the generated code and the
# loader's shim). robot.so is the build's own: the shim linked with the robot's library, compiled
# from generated/<robot>/, which the staleness test proves to be what the generator emits now.
# The tests of the loader's own compile path use caches of their own (test_cache.py, test_loader).
file(REMOVE_RECURSE "${CACHE}")
foreach(robot IN LISTS ROBOTS)
  file(SHA256 "${SOURCE_DIR}/robots/${robot}.yaml" key)
  set(entry "${CACHE}/${key}-${VERSION}")
  file(MAKE_DIRECTORY "${entry}/src")
  file(COPY "${SOURCE_DIR}/generated/${robot}/${robot}.cpp" "${SOURCE_DIR}/generated/${robot}/${robot}.h"
            "${SOURCE_DIR}/generated/${robot}/${robot}.hpp" "${SEED_DIR}/${robot}/dynreg_loader_shim.cpp"
       DESTINATION "${entry}/src")
  file(COPY "${SEED_DIR}/${robot}/robot.so" DESTINATION "${entry}")
endforeach()
