// __LINE__ is builtin; redefining it warns.
#define __LINE__ 7
