#define STRATA_BENCH_ENTRY run_mcl_bench
#include "mcl_bench.cpp"
