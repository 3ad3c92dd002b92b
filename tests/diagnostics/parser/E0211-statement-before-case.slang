// E0211: statements in a switch must follow a label.
void choose(int mode)
{
    switch (mode)
    {
        mode = 3;
    case 0:
        break;
    }
}
