// E0204: a declaration was expected at module scope.
float4 tint;
return tint;
