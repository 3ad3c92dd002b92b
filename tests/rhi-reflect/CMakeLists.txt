# Block cursor, type IDs and variant cache tests.
