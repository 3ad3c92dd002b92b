// An access-controlled module for E0506: a public struct with an internal member, an internal function.
module access_lib;

public struct Surface {
    public float albedo;
    internal float cached;
};

internal float scaleInternal(float x) { return x * 2; }
public float scalePublic(float x) { return scaleInternal(x); }
