// Catch2 main for the geometry-processing tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
