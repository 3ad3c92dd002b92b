# The scene model and glTF loader.
