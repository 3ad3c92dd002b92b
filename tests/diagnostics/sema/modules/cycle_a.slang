// Half of an import cycle (see E0502-import-cycle.slang).
import cycle_b;
float fromA() { return 1; }
