add_executable(facet-rhi-demo RhiDemo.cpp DemoScene.cpp)
target_link_libraries(facet-rhi-demo PRIVATE facet_backends facet_window facet_common glm::glm)
