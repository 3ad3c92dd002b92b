// A part of module `lighting` (E0504-wrong-implementing.slang includes it into another module).
implementing lighting;

float3 ambient() { return float3(0.03, 0.03, 0.03); }
