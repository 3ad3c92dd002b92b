// A `static const` requirement the conforming type does not declare.
interface IMyValue { static const int value; };
struct Nothing : IMyValue { int other; };
