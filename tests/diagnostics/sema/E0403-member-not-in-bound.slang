// The generic body uses a method IBxDF does not declare: an error here, though nothing instantiates it.
interface IBxDF { float3 eval(float3 wo, float3 wi); };
float3 integrate<B : IBxDF>(B bxdf, float3 wo) {
    return bxdf.sample(wo);
}
