// E0202: an expression was expected.
float scale(float x)
{
    return x * ;
}
