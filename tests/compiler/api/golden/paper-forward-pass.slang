//REFLECT-FILE: ../../sema/accept/paper/forward_pass.slang
//REFLECT-ENTRY: forwardPass fragment
//REFLECT-SPECIALIZE: TexturedLambertian,LightPair<DirectionalLight,LightArray<PointLight,4>>
// The paper's listing 3 specialized: the global camera block, then the entry's material and light blocks in
// parameter order, each laid out as its concrete type.
