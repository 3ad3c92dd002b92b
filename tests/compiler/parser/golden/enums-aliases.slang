// Enums (plain, scoped, with an underlying type, explicit and implicit values, a trailing comma) and type
// aliases (typedef with arrays and generics, typealias, generic typealias).

enum Channel { Red, Green, Blue = 4, Alpha };
enum class Mode : uint { Off = 0, On = 1 << 0, Auto = 1 << 1, };
enum struct Quality { Low, High }
enum Forward : int;

typedef float4 Color;
typedef float Kernel[9];
typedef vector<half, 3> Half3;
typedef LightPair<DirectionalLight, PointLight> TwoLights;
typealias Vec3 = vector<float, 3>;
typealias Pair<T> = Tuple<T, T>;
typealias Handle<T : IOpaque> = DescriptorHandle<T>;

Mode currentMode = Mode::Auto;
Channel channel = Channel.Green;
