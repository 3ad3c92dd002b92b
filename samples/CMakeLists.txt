# Runnable programs, smallest first.
add_subdirectory(rhi-demo)
