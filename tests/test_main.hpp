#pragma once
// The GoogleTest main that every suite shares (test_main.cpp) and the hooks a suite gives it.
namespace granmix::test {

//! What a suite adds to the shared main; each member may stay empty.
struct MainHooks {
  //! Runs first, with the whole command line (before GoogleTest and Kokkos take their options
  //! out of it, and before the process-wide settings): reads the suite's own options. A value
  //! >= 0 ends the process with that exit code and runs no test (the io suite's crash child,
  //! which starts Kokkos itself); -1 goes on.
  int (*start)(int argc, char** argv) = nullptr;
  //! After Kokkos::initialize, before the tests: false ends the process with exit code 1 and
  //! runs no test (the kernel suite's backend and thread check).
  bool (*ready)() = nullptr;
};

//! Installs a suite's hooks. Call it from a namespace-scope initialiser in one of the suite's
//! files (`const bool hooked = set_main_hooks({...});`): it runs before main. Returns true.
bool set_main_hooks(const MainHooks& hooks);

}  // namespace granmix::test
