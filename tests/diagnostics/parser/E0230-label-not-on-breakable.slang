// E0230: a statement label must precede a loop or a switch (the only statements `break label;` can leave).
int f(int x) {
    done: x = x + 1;
    return x;
}
