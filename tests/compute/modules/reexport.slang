// Imported by tests/compute/import-exported.slang: re-exports arith, adds a function of its own.
__exported import arith;

int square(int x) { return x * x; }
