// An interface-typed shader parameter is specialized from the host: it can be called, but copying it into an
// interface-typed value (boxing a value whose type only the host knows) is refused.
interface ILight { float intensity(); };
struct Sun : ILight { float power; float intensity() { return power; } };
ILight gLight;

float brightness() {
    ILight local = gLight;
    return local.intensity();
}
