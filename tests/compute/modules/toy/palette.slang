// A file of module shader_toy in a subfolder (`__include "toy/palette";`), naming its module by file name.
implementing "shader-toy";

static const int kPeak = 6;
public int paletteIndex(int i) { return (i * 5 + baseOffset()) % 8; }
