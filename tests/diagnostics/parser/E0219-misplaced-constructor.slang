// E0219: '__init' declares a constructor, which needs a type to construct.
__init(int value)
{
}
