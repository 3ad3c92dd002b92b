// Imported by toy/vec-ops.slang from its own folder.
int siblingBias() { return 100; }
