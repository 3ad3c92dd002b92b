// Division by zero in an evaluated operand.
#if 4 / (2 - 2)
#endif
