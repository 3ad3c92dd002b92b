// A function returning float4 that returns nothing.
float4 main() : SV_Target {
    return;
}
