// Generic value parameters (`let N : int`): array sizes, loop bounds, vector dimensions (`vector<float, N>`),
// inferred from an argument's size and given explicitly, and a default value.
struct Kernel<let N : int> {
    float weights[N];

    float apply(float samples[N]) {
        float sum = 0;
        for (int i = 0; i < N; ++i) sum += samples[i] * weights[i];
        return sum;
    }
};

struct RingBuffer<T, let Capacity : int = 8> {
    T items[Capacity];
    int head;

    [mutating]
    void push(T value) {
        items[head] = value;
        head = (head + 1) % Capacity;
    }
};

float sumOf<let N : int>(float values[N]) {
    float s = 0;
    for (int i = 0; i < N; ++i) s += values[i];
    return s;
}

// Vector dimension as a parameter: works for float2, float3 and float4 alike.
float maxComponent<let N : int>(vector<float, N> v) {
    float m = v[0];
    for (int i = 1; i < N; ++i) m = max(m, v[i]);
    return m;
}

vector<float, N> scaleBy<let N : int>(vector<float, N> v, float s) { return v * s; }

float lengthSquared<let N : int>(vector<float, N> v) { return dot(v, v); }

matrix<float, N, N> identityScaled<let N : int>(matrix<float, N, N> m, float s) { return m * s; }

float use(float3 color, float4 plane) {
    Kernel<3> k;
    k.weights[0] = 0.25;
    k.weights[1] = 0.5;
    k.weights[2] = 0.25;
    float taps[3] = { 1, 2, 3 };
    RingBuffer<float3> history;  // Capacity defaults to 8
    history.head = 0;
    history.push(color);
    RingBuffer<float, 4> small;
    small.head = 0;
    float4 scaled = scaleBy(plane, 2.0);
    float3x3 m = identityScaled<3>(float3x3(1, 0, 0, 0, 1, 0, 0, 0, 1), 2.0);
    return k.apply(taps) + sumOf(taps) + sumOf<3>(taps) + maxComponent(color) + maxComponent<4>(plane) +
           lengthSquared(scaled) + m[0][0] + history.items[0].x;
}
