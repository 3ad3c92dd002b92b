// cycle_a imports cycle_b, which imports cycle_a again.
import cycle_a;
float f() { return fromA(); }
