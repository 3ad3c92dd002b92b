// ILogical's logical requirements (and, or, not) on a type parameter are not supported yet: a located E0002.
int f<T : IInteger>(T a, T b) { return a.and(b).toInt(); }
