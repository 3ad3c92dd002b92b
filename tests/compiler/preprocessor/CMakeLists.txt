# The preprocessor's tests (filled in with the preprocessor).
