// E0209: an 'else' without its 'if'.
void choose(int mode)
{
    int value = 1;
    else value = 2;
}
