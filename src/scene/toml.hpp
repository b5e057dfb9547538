#pragma once
//! toml++ (Debian's libtomlplusplus-dev), for every file that reads or writes TOML. Under nvcc
//! (the CUDA build compiles every file with it) CUDA's headers define __noinline__ as a macro,
//! which breaks toml++'s __has_attribute(__noinline__) test: the macro is hidden around the include.
#if defined(__CUDACC__)
#pragma push_macro("__noinline__")
#undef __noinline__
#endif
#include <toml++/toml.h>
#if defined(__CUDACC__)
#pragma pop_macro("__noinline__")
#endif
