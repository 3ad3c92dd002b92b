# Scene loading tests.
