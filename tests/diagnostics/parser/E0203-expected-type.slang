// E0203: a type was expected (here, for a parameter).
void blend(float4 a, 0.5)
{
}
