// Imports b; imported by main.slang (tests/compiler/api/binding-order/main.slang).
module a;
import b;
public struct AData { public float4 v; };
public ParameterBlock<AData> gA;
