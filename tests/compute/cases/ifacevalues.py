"""Models of the ifacevalues-*.slang programs: interface-typed values, dynamic dispatch, `is` (issue 13 items 2-3).

Each case restates in Python what the shader computes, from the program's own logic, never from Facet's output.
"""


def case_ifacevalues_static():
    add_run = lambda offset, x: x + offset
    scale_run = lambda scale, pad, x: int(x * scale) + pad[0] - pad[1]
    apply = lambda run, x: run(x) * 10
    pad = (7, 3)
    return ints([add_run(5, 2),
                 apply(lambda x: add_run(5, x), 3),
                 scale_run(2.5, pad, 4),
                 100 + scale_run(0.5, pad, 8),
                 add_run(5 + 10, 1),          # bumped through the interface-typed copy
                 add_run(5, 1),               # the original is unchanged
                 apply(lambda x: scale_run(2.5 + 1, pad, x), 2)])


def case_ifacevalues_dynamic():
    kinds = [0, 1, 2, 1, 0, 2, 2, 0]

    def make(kind, v):
        if kind == 0:
            return (3.0 * v * v, 0)                  # Circle: area, corners
        if kind == 1:
            return (v * (v + 1.0), 4)                # Rect
        return (0.5 * v * 4.0, 3 + 10)               # Tri with tag 10

    out = []
    for i in range(8):
        s = make(kinds[i], float(i + 1))
        nxt = kinds[(i + 1) % 8]
        t = s if nxt == 2 else make(nxt, 2.0)
        describe = int(s[0] * 4.0) * 100 + s[1]
        out.append(describe * 1000 + t[1])
    return ints(out)
