# Renderer image tests.
