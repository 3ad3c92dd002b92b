// The other half of the cycle: it imports cycle_a, which is being checked.
import cycle_a;
float fromB() { return 2; }
