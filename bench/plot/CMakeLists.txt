# Plot and table writer for benchmarks.
