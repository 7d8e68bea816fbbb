// Catch2's main, compiled once for every test executable (library dynreg_catch_main): its
// implementation is the largest part of <catch2/catch.hpp>, and each area compiled its own copy.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
