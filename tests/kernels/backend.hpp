#pragma once
// Runs a test body on the backend chosen on the command line (--backend=serial|openmp|cuda; the
// kernel suite's hook of the shared main reads it, backend.cpp), through the project's one
// dispatch from a Backend to its execution space (src/driver/dispatch_backend.hpp).
#include "driver/dispatch_backend.hpp"

#include <utility>

namespace granmix::test {

//! The backend of this run of the kernel suite (serial unless --backend says otherwise).
extern Backend backend;

template <class F>
void on_backend(F&& f) {
  dispatch_backend(backend, std::forward<F>(f));
}

}  // namespace granmix::test
