// `__AttributeUsage` takes an `_AttributeTargets` case (or several joined with `|`).
[__AttributeUsage(_AttributeTargets.Everything)]
struct BadTargetAttribute { int value; };

[__AttributeUsage(3)]
struct NumberTargetAttribute { int value; };
