// '+' and '-' pasted give '+-', which is no single token.
#define CAT(a, b) a ## b
#if (CAT(1, +) 2)
#endif
