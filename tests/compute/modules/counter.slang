// Module counter, access-controlled (tests/compute/modules-access.slang): its importers see the public
// declarations; a private field behind public methods, an internal method behind a public one.
module counter;

public interface ICounter {
    int next(int x);  // an interface's members are as visible as the interface
};

public struct Counter : ICounter {
    private int m_step;
    public __init(int step) { m_step = step; }
    public int next(int x) { return x + m_step; }
    internal int hidden() { return m_step * 100; }
    public int viaHidden() { return hidden() + 1; }
};

public enum Speed { Slow = 1, Fast = 4 };

public int runTwice<C : ICounter>(C c, int x) { return c.next(c.next(x)); }
