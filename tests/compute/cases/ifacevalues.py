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


def case_ifacevalues_is():
    picks = [2, 0, 3, 1]
    # Each counter: (kind, state); value and step restate the shader's methods.
    def make(k):
        return {0: ('flag', True), 1: ('moded', (3, 5)), 2: ('grid', [[1.0, 2.0], [3.0, 4.0]]), 3: ('offset', (10, 4, 7))}[k]

    def value(c):
        kind, s = c
        if kind == 'flag':
            return 1 if s else 0
        if kind == 'moded':
            return s[0] * 100 + s[1]
        if kind == 'grid':
            return int(s[0][0] + s[0][1] * 10 + s[1][0] * 100 + s[1][1] * 1000)
        return s[0] - s[1] + s[2]

    def step(c):
        kind, s = c
        if kind == 'flag':
            return (kind, not s)
        if kind == 'moded':
            return (kind, (9 if s[0] == 3 else 3, s[1] + 1))
        if kind == 'grid':
            return (kind, [s[0], [s[1][0] + 1.0, s[1][1] + 2.0]])
        return (kind, (s[0], s[1], s[2] * 2))

    kind_id = {'flag': 1, 'moded': 2, 'grid': 3, 'offset': 4}
    counters = [make(k) for k in picks]
    out = [0] * 12
    for i in range(4):
        out[i] = kind_id[counters[i][0]] * 100000 + value(counters[i])
        counters[i] = step(counters[i])
        out[4 + i] = value(counters[i])
    c = step(counters[3])
    out[8] = value(c)
    out[9] = value(counters[3])
    out[10] = 1 if counters[0][0] == 'grid' else 0
    out[11] = 1 if counters[1][0] == 'grid' else 0
    return ints(out)


def case_ifacevalues_as():
    kinds = [1, 0, 2, 1]
    out = [0] * 14
    for i, k in enumerate(kinds):
        # make(k): 0 Apple(weight 7), 1 Pear(size 12, ripe), 2 Plum(seeds 1, 2, 3)
        out[i] = 12 * 10 + 1 if k == 1 else -1
        out[4 + i] = 7 if k == 0 else -2
        out[8 + i] = 3 * 100 + (1 + 2 + 3) if k == 2 else -3
    out[12] = 9
    out[13] = 5
    return ints(out)


def case_ifacevalues_if_let():
    kinds = [2, 0, 3, 1, 1, 2]
    out = []
    for i, k in enumerate(kinds):
        n = i + 1
        if k == 0:
            out.append(1000 + n * 10 + 2)            # Bird: wings, 2 legs
        elif k == 1:
            out.append(2000 + int(n * 1.5 * 2.0))   # Dog: speed * 2
        elif k == 2:
            out.append(3000 + n * (n + 1))           # Ant: size.x * size.y
        else:
            out.append(-0 - 1)                       # Snake: no binding matches, -legs - 1
    return ints(out)


def case_ifacevalues_property():
    kinds = [1, 0, 1]
    out = []
    for i, k in enumerate(kinds):
        if k == 0:
            c = 3 + i
            out.append(c * 10 + c * 2)
        else:
            out.append((int(5.0 * i) + 100) * 10 + 7)
    return ints(out)


def case_ifacevalues_generic_conformer():
    leaf = 4
    box = leaf + 1          # Box<Leaf>.get = inner.get() + 1
    box_box = box + 1       # Box<Box<Leaf>>
    return ints([box, box_box])
