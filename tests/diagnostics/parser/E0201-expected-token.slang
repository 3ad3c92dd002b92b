// E0201: a specific token was expected; the message names the token found.
struct Material
{
    float3 albedo
}
