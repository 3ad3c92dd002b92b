// E0205: a name was expected; keywords are not names.
struct
{
    int count;
};
float3 struct;
