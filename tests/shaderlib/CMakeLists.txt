# Shader library tests.
