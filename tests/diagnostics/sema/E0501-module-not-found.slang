// No module of that name is on the module path.
import lighting.missing;
float f() { return 1; }
