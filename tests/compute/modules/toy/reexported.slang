// Re-exported by toy-all.slang.
int exported(int x) { return x * x * x; }
