// Module shader_toy, the primary file: tests/compute/modules-include.slang imports it as `shader_toy`
// (Slang's file-name rule: underscores in the name are hyphens in the file). Three files, one scope.
module shader_toy;
__include shader_toy;     // a file including itself: allowed, no effect
__include toy_parts;      // toy-parts.slang
__include "toy/palette";  // toy/palette.slang

public struct Ripple {
    public int amplitude;
    public int height(int x) { return amplitude * wave(x); }  // wave: internal, in toy-parts.slang
    public int peak() { return amplitude * kPeak; }           // kPeak: internal, in toy/palette.slang
};

public Ripple makeRipple(int a) {
    Ripple r;
    r.amplitude = a;
    return r;
}

public int toyScale(int x) { return scaleBy(x, 4); }

// Internal (no modifier in a module that uses them): the other files of the module see it, importers do not.
int baseOffset() { return 10; }
