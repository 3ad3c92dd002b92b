// E0208: a brace still open at the end of the file.
void shade()
{
    float3 color = 0;
