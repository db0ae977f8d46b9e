// Force-included into the fuzz build (CMakeLists.txt): toml++'s internal asserts compiled out,
// as in the GCC-built library the program links.
#pragma once
#define TOML_ASSERT(expr) static_cast<void>(0)
