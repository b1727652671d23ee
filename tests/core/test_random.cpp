#include <catch2/catch.hpp>

#include "ssmc/random.hpp"

TEST_CASE("Rng: same seed, same stream; derived streams differ", "[random]") {
  ssmc::Rng a(42), b(42), c(ssmc::derive_seed(42, "fading"));
  for (int i = 0; i < 100; ++i) {
    const auto x = a(), y = b();
    REQUIRE(x == y);
  }
  CHECK(ssmc::derive_seed(42, "fading") != ssmc::derive_seed(42, "shadowing"));
  CHECK(ssmc::derive_seed(42, "fading", 0) != ssmc::derive_seed(42, "fading", 1));
  CHECK(c() != ssmc::Rng(42)());
}

TEST_CASE("Rng: uniform and normal moments", "[random]") {
  ssmc::Rng rng(2024);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    su += u;
    const double z = rng.normal();
    sn += z;
    sn2 += z * z;
  }
  CHECK(su / n == Approx(0.5).margin(0.005));
  CHECK(sn / n == Approx(0.0).margin(0.01));
  CHECK(sn2 / n == Approx(1.0).margin(0.01));
}

TEST_CASE("FNV-1a 64: the published test vectors", "[random][hash]") {
  // Fowler-Noll-Vo reference values (offset basis for the empty text).
  STATIC_REQUIRE(ssmc::fnv1a64("") == 0xcbf29ce484222325ULL);
  CHECK(ssmc::fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(ssmc::fnv1a64("foobar") == 0x85944171f73967e8ULL);
  CHECK(ssmc::fnv1a64_hex("a") == "af63dc4c8601ec8c");
  CHECK(ssmc::fnv1a64_hex("") == "cbf29ce484222325");
}
