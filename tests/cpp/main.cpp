// Shared Catch2 v2 main for every C++ test executable (tests/cpp/<module>/*.test.cpp).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
