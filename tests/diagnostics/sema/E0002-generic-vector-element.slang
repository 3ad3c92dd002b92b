// `vector<T, N>` with a generic element type is not supported yet: a located E0002, never wrong code.
T last<T, let N : int>(vector<T, N> v) { return v[N - 1]; }
