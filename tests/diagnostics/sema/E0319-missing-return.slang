// A warning, not an error: when the light is neither a point nor a spot light, control reaches the end of
// a function that must return an attenuation.
enum LightKind { Point, Spot, Directional };

float attenuation(LightKind kind, float distance, float cosAngle) {
    if (kind == Point)
        return 1.0 / max(distance * distance, 1e-4);
    else if (kind == Spot)
        return smoothstep(0.8, 0.95, cosAngle) / max(distance * distance, 1e-4);
}
