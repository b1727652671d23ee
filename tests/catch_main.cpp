// Catch2's implementation and main, compiled once for every test program: Catch 2's single header
// takes over a minute to compile with its implementation, and each area used to compile its own.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
