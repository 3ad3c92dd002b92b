// A user attribute applies only to the kinds of declaration its `__AttributeUsage` names.
[__AttributeUsage(_AttributeTargets.Function)]
struct EntryRoleAttribute { string role; };

[__AttributeUsage(_AttributeTargets.Struct)]
struct PassAttribute {};

[EntryRole("shadow")]
uniform int notAFunction;

[Pass]
int notAStruct() { return 0; }
