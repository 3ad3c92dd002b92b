# Benchmark programs: each prints its figures. None of them is a test.
add_subdirectory(rhi-draws)
add_subdirectory(frontend)
add_subdirectory(compile)
add_subdirectory(plot)
add_subdirectory(render)
