// lighting_part.slang begins with `implementing lighting;`: it is a file of module lighting, not a module.
import lighting_part;
float f() { return 1; }
