// Imported by a.slang and by main.slang (tests/compiler/api/binding-order/main.slang).
module b;
public struct BData { public float4 v; };
public ParameterBlock<BData> gB;
