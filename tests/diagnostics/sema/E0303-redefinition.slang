// Two structs with one name in the same scope.
struct Material { float3 albedo; };
struct Material { float roughness; };
