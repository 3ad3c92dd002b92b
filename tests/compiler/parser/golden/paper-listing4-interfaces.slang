// Listing 4 of the Slang paper: interfaces for surface reflectance functions and material patterns. Each
// implementation of IMaterial is associated with the type of reflectance function it yields.

interface IBxDF
{
    float3 eval(float3 wo, float3 wi);
}

interface IMaterial
{
    associatedtype Pattern : IBxDF;
    Pattern evalPattern(SurfaceGeometry geom);
}
