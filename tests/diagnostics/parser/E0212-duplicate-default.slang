// E0212: two 'default' labels in one switch.
void choose(int mode)
{
    switch (mode)
    {
    default:
        break;
    case 1:
        break;
    default:
        break;
    }
}
