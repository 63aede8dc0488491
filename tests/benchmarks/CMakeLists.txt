# Google Benchmark binaries (not tests); see README "Benchmarks".
