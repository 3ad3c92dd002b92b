// E0217: functions cannot be declared inside a function body.
float outer(float x)
{
    float inner(float y) { return y * 2; }
    return x;
}
