// A file of module shader_toy (included by shader-toy.slang as `__include toy_parts;`).
implementing shader_toy;

internal int wave(int x) { return x * x - baseOffset(); }
int scaleBy(int x, int k) { return x * k + paletteIndex(0); }  // paletteIndex: in toy/palette.slang
