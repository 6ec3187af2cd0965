# benchmarks (placeholder)
