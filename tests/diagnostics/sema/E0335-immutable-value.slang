// A `let` value is immutable: it cannot be assigned, incremented or passed as an out argument.
void bump(inout int x) { x++; }
int f() {
    let limit = 4;
    limit = 5;
    let point = float2(1, 2);
    point.x += 1;
    bump(limit);
    return limit;
}
