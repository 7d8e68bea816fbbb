# dynreg_sanitizer_defaults(): with DYNREG_SANITIZE, adds cmake/sanitizer_defaults.cpp (the
# sanitizers' default options and the one LeakSanitizer suppression, for CLN) to every executable
# and shared module defined so far, so that no sanitized binary depends on a hand-set environment.
# Called once, at the end of the top-level CMakeLists.txt, after every target exists.

function(_dynreg_collect_targets dir out)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    _dynreg_collect_targets("${sub}" sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

function(dynreg_sanitizer_defaults)
  _dynreg_collect_targets("${PROJECT_SOURCE_DIR}" targets)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE" OR type STREQUAL "SHARED_LIBRARY" OR type STREQUAL "MODULE_LIBRARY")
      target_sources(${t} PRIVATE "${PROJECT_SOURCE_DIR}/cmake/sanitizer_defaults.cpp")
    endif()
  endforeach()
endfunction()
