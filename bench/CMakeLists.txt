# Google Benchmark micro-benchmarks (docs/performance.md): simulated steps per
# second per domain, and the per-batch cost of the estimators and Gamma.
add_executable(tadell_bench rollout_bench.cc)
target_link_libraries(tadell_bench PRIVATE tadell_lib benchmark::benchmark tadell_warnings)
set_target_properties(tadell_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Every benchmark once, briefly: the bench binary still runs (label bench;
# `ctest --preset bench`). Not a measurement; see docs/performance.md.
add_test(NAME bench_smoke COMMAND tadell_bench --benchmark_min_time=0.01)
set_tests_properties(bench_smoke PROPERTIES LABELS bench TIMEOUT 300)
