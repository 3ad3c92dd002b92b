// A user attribute's arguments are its attribute struct's fields, in order, of their types.
[__AttributeUsage(_AttributeTargets.Var)]
struct MaxValueAttribute
{
    int value;
    string description;
};

[MaxValue(12)]
uniform int tooFew;

[MaxValue(12, "limit", 3)]
uniform int tooMany;

[MaxValue("twelve", "limit")]
uniform int wrongType;
