// E0207: a closing brace with no opening one.
struct Light
{
    float3 color;
}
}
