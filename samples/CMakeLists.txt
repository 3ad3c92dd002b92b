# Runnable programs, smallest first.
add_subdirectory(rhi-demo)
add_subdirectory(facet-run)
add_subdirectory(facet-render)
