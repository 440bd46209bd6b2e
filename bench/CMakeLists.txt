# benchmarks (none yet)
