// E0210: a 'case' label outside a switch statement.
void choose(int mode)
{
    case 1: mode = 2;
}
