# Runs facetc -reflection-json on SOURCE and compares the file it writes with GOLDEN.
get_filename_component(out_dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
execute_process(COMMAND "${FACETC}" "${SOURCE}" -target spirv -entry computeMain -stage compute -o "${OUT}.spv"
                        -reflection-json "${OUT}"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "facetc failed (${rc}):\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}" "${GOLDEN}" RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "${OUT} differs from ${GOLDEN}")
endif()
