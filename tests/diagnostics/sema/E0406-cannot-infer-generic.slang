// T appears in no parameter, so the call cannot determine it.
interface IDefault { };
float pick<T : IDefault>(float x) { return x; }
float use() { return pick(1.0); }
