// Deliberately calls libm's sinf and the heap: check_core_symbols.sh must reject this archive.
#include <cmath>

float rvp_canary_sin(float x) { return std::sin(x); }
int* rvp_canary_new() { return new int(1); }
