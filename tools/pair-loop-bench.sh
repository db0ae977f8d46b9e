#!/bin/sh
# Builds and runs tools/pair-loop-bench.cpp with the solver's Release flags (CMakeLists.txt):
# what one neighbour entry of the fluid pass costs on this machine, and what each pair once,
# plain loads instead of gathers, or single precision would change. Usage: tools/pair-loop-bench.sh [repeats]
set -e
cd "$(dirname "$0")/.."
mkdir -p build
${CXX:-g++} -std=c++20 -O3 -DNDEBUG -march=native -fno-math-errno -fopenmp tools/pair-loop-bench.cpp -o build/pair-loop-bench
exec build/pair-loop-bench "$@"
