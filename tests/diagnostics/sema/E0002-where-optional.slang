// Optional conformances are not supported yet: a located E0002.
interface IFoo { int foo(); };
int f<T>(T arg) where optional T : IFoo { return 0; }
