// Imported by a.slang and by main.slang (tests/compiler/api/binding-order/main.slang).
module b;
struct BData { float4 v; };
public ParameterBlock<BData> gB;
