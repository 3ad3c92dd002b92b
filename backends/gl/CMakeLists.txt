add_library(facet_backend_gl STATIC Stub.cpp)
target_include_directories(facet_backend_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(facet_backend_gl PUBLIC facet_rhi)
