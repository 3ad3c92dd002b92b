# Renderer benchmark.
