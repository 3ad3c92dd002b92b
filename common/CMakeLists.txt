# facet_common: Result/Status, images and PNG files. Depends on nothing else of Facet.
add_library(facet_common STATIC src/Image.cpp)
add_library(facet::common ALIAS facet_common)
target_include_directories(facet_common PUBLIC include)
target_link_libraries(facet_common PRIVATE PkgConfig::STB)
