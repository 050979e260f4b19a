#define STRATA_BENCH_ENTRY run_pose_graph_bench
#include "pose_graph_bench.cpp"
