# facet-render: the glTF forward renderer (three shading-system designs).
add_subdirectory(scene)
