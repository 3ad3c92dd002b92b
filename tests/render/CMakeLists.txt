# facet-render: every scene x design x backend renders the same image (and the built-in scene matches its
# stored reference); the command line renders the built-in scene and refuses malformed scenes cleanly.
add_executable(facet_render_image_tests RenderImageTest.cpp BlockLayoutCompatTest.cpp FaceCullingTest.cpp
               InterfaceParamsRenderTest.cpp)
target_link_libraries(facet_render_image_tests PRIVATE facet_render facet_test_harness facet_test_main)
target_compile_definitions(facet_render_image_tests PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
facet_add_gtest(facet_render_image_tests)

# The CLI: the README's demo command (built-in scene, default design), each design on each backend with
# validation on, and the help text.
foreach(backend vulkan gl-egl gl-osmesa)
  foreach(design blocks preprocessor uber interfaces)
    add_test(NAME FacetRender.${design}.${backend}
             COMMAND facet-render --backend ${backend} --design ${design} --width 160 --height 90 --frames 2
                     --validation --output ${CMAKE_BINARY_DIR}/test-output/facet-render-${design}-${backend}.png)
    set_tests_properties(FacetRender.${design}.${backend} PROPERTIES ENVIRONMENT "${FACET_DRIVER_ENV}")
  endforeach()
endforeach()
add_test(NAME FacetRender.Help COMMAND facet-render --help)
set_tests_properties(FacetRender.Help PROPERTIES PASS_REGULAR_EXPRESSION "--design uber\\|preprocessor\\|blocks")

# Malformed scenes (assimp-testmodels' broken files): exit status 1 with an error naming the file, never a
# crash (a signal gives another status), and never a picture.
set(FACET_BAD_SCENES
  IndexOutOfRange/IndexOutOfRange.gltf
  IndexOutOfRange/AllIndicesOutOfRange.gltf
  MissingBin/BoxTextured.gltf
  wrongTypes/badArray.gltf
  wrongTypes/badNumber.gltf
  wrongTypes/badObject.gltf
  wrongTypes/badString.gltf
  wrongTypes/badUint.gltf
  RecursiveNodes/RecursiveNodes.gltf
  SchemaFailures/sceneWrongType.gltf)
foreach(bad ${FACET_BAD_SCENES})
  string(REPLACE "/" "." name "${bad}")
  add_test(NAME FacetRender.RejectsMalformed.${name}
           COMMAND sh -c "rm -f \"$2\"; out=$(\"$0\" --scene \"$1\" --output \"$2\" 2>&1); rc=$?; echo \"$out\"; echo \"exit status $rc\"; test $rc -eq 1 && test ! -e \"$2\" && echo \"$out\" | grep -q \"error\""
                   $<TARGET_FILE:facet-render> /usr/share/assimp/models/glTF2/${bad}
                   ${CMAKE_BINARY_DIR}/test-output/must-not-exist-${name}.png)
  set_tests_properties(FacetRender.RejectsMalformed.${name} PROPERTIES ENVIRONMENT "${FACET_DRIVER_ENV}")
endforeach()

# --window: the frames shown in a GLFW window on a virtual X display (Vulkan swapchain, GL through EGL).
if(FACET_XVFB_RUN)
  foreach(backend vulkan gl-egl)
    add_test(NAME FacetRender.WindowUnderXvfb.${backend}
             COMMAND sh -c "exec ${FACET_XVFB_RUN} -a -n $((100 + $$ % 20000)) \"$0\" --window --backend $1 --objects 8 --width 320 --height 180 --frames 3 --validation --output \"\""
                     $<TARGET_FILE:facet-render> ${backend})
    # One virtual display at a time: two xvfb-run started together can pick the same display number.
    set_tests_properties(FacetRender.WindowUnderXvfb.${backend} PROPERTIES ENVIRONMENT "${FACET_DRIVER_ENV}"
                         RESOURCE_LOCK xvfb)
  endforeach()
endif()
