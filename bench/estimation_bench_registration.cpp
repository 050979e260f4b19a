#define STRATA_BENCH_ENTRY run_registration_bench
#include "registration_bench.cpp"
