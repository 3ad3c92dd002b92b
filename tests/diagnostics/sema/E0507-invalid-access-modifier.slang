// A type definition cannot be private; neither can an interface requirement.
private struct Hidden {
    float x;
};

interface IShape {
    private float area();
};
