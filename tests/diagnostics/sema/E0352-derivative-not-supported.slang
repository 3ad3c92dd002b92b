// The autodiff attributes are accepted, but a derivative cannot be generated.
[Differentiable]
float square(float x) { return x * x; }

float slope(float x) {
    return fwd_diff(square)(diffPair(x, 1.0)).d;
}
