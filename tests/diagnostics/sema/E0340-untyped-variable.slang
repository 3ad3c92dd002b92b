// `let` needs an initial value; `var` needs a type or an initial value.
int f() {
    let a;
    var b;
    let c : int;
    return 0;
}
