// Catch2 main for the thrust-in-envelope tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
