# Tools that generate parts of the shader library (the LTC fit for quad lights).
# facet_ltc: the fit's math (GGX lobe, LTC distributions, polygon integral, table text), shared by the tool
# and the quad-light tests.
add_library(facet_ltc STATIC LtcMath.cpp LtcFit.cpp LtcTable.cpp)
target_include_directories(facet_ltc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facet_ltc PUBLIC facet_common)

# facet-fit-ltc --write|--check shaderlib/lights/quad_light_ltc_table.slang (docs/quad-light.md).
add_executable(facet-fit-ltc fit_ltc.cpp)
target_link_libraries(facet-fit-ltc PRIVATE facet_ltc)
