// E0370: `break label;` names no enclosing loop or switch (a label only covers its own statement).
int f(int n) {
    int total = 0;
    first: for (int i = 0; i < n; ++i) total += i;
    for (int j = 0; j < n; ++j) {
        if (j == 3) break first;
        if (j == 4) break missing;
    }
    return total;
}
