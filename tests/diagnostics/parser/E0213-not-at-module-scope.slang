// E0213: imports belong at module scope.
struct Scene
{
    import lights;
    int count;
}
