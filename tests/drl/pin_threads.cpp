// The deep-RL tests pin LibTorch and BLAS to one thread before any test runs, as every entry point
// of the deep-RL code does (threads.hpp). A static initialiser, so that the program keeps Catch's
// main (tests/catch_main.cpp); LibTorch's own initialisers have run by then (it is a shared
// library, initialised before the program).
#include "ssmc/drl/threads.hpp"

namespace {
[[maybe_unused]] const bool threads_pinned = (ssmc::drl::pin_threads(), true);
}  // namespace
