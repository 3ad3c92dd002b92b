# The compute corpus: every NAME.slang here runs through facet-run on every backend the suite runs
# (FACET_BACKENDS, default all three) and its `out` buffers must equal NAME.expected word for word. One ctest per
# file, labelled `compute`; facet-run keeps the Vulkan validation layer / GL debug output on and fails on any
# message from them. The expected words come from expected.py, computed without Facet.
if(NOT TARGET facet-run)
  message(STATUS "tests/compute: no facet-run target in this configuration, so the compute corpus is not registered")
  return()
endif()

file(GLOB FACET_COMPUTE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.slang)
foreach(source IN LISTS FACET_COMPUTE_TESTS)
  get_filename_component(name ${source} NAME_WE)
  add_test(NAME compute.${name}
           COMMAND ${CMAKE_COMMAND} -DFACET_RUN=$<TARGET_FILE:facet-run> -DSOURCE=${source}
                   -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/${name}.expected
                   -DMODULES=${CMAKE_CURRENT_SOURCE_DIR}/modules -P ${CMAKE_CURRENT_SOURCE_DIR}/RunComputeTest.cmake)
  set_tests_properties(compute.${name} PROPERTIES LABELS compute ENVIRONMENT "${FACET_DRIVER_ENV}" TIMEOUT 120)
endforeach()

# facet-run's own error paths: each file says the error it must produce (`// EXPECT_ERROR: text`).
file(GLOB FACET_RUN_ERROR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/errors/*.slang)
foreach(source IN LISTS FACET_RUN_ERROR_TESTS)
  get_filename_component(name ${source} NAME_WE)
  file(STRINGS ${source} expectLine REGEX "^// EXPECT_ERROR: ")
  string(REPLACE "// EXPECT_ERROR: " "" expectText "${expectLine}")
  add_test(NAME compute.errors.${name}
           COMMAND ${CMAKE_COMMAND} -DFACET_RUN=$<TARGET_FILE:facet-run> -DSOURCE=${source}
                   "-DEXPECT_ERROR=${expectText}" -DMODULES=${CMAKE_CURRENT_SOURCE_DIR}/modules
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/RunComputeTest.cmake)
  set_tests_properties(compute.errors.${name} PROPERTIES LABELS compute ENVIRONMENT "${FACET_DRIVER_ENV}" TIMEOUT 60)
endforeach()

# The .expected files are what expected.py computes (it rewrites them; --check only compares).
# Required (scripts/install-deps.sh installs python3), so the check can never silently drop out of the suite.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME compute.expected-files-current
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/expected.py --check)
set_tests_properties(compute.expected-files-current PROPERTIES LABELS compute)
