# Google Benchmark programs, one per layer.
