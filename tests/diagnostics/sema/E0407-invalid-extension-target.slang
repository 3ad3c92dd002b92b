// Only structs and interfaces can be extended.
interface IScaled { float scale(); };
extension float : IScaled { float scale() { return 1.0; } };
