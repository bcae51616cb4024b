// Placeholder: benchmarks of the optimal method (issue 4).
