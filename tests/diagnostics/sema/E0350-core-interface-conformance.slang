// A user struct cannot claim IArithmetic: the core interfaces stand for the builtin types' operators.
struct Money : IArithmetic {
    int cents;
};
