// Module toy.vec_ops (tests/compute/modules-dotted.slang): its `import sibling;` is found in this file's own
// folder (toy/), which is not on the search path.
import sibling;

struct Pair {
    int a;
    int b;
};

int dotPair(Pair p, Pair q) { return p.a * q.a + p.b * q.b + siblingBias(); }
