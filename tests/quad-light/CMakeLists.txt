# Quad light tests.
