"""Models of the ifaceparams-*.slang programs: interface-typed shader parameters and global generic type
parameters (issue 13 items 1 and 4), specialized by the files' globalSpecializationArg /
entryPointSpecializationArg lines.

Each case restates in Python what the shader computes for the concrete types its arguments name.
"""


def case_ifaceparams_global():
    # gShape = Rect{w=3, h=4}, gBias = 100, gOp = Doubler{offset=7}
    area, code = 3 * 4, 1
    apply = lambda x: 2 * x + 7
    return ints([area + 100, code, apply(area), code * 1000 + area, apply(100)])


def case_ifaceparams_type_param():
    # P = Cube (x^3, degree 3), S = Triple (3x); inputs 2 3 4 5
    raise_, degree, scale = (lambda x: x ** 3), 3, (lambda x: 3 * x)
    return ints([raise_(2), degree, raise_(3) + degree, scale(4), scale(5), raise_(scale(1))])


def case_ifaceparams_block():
    # gSource = Table{values=[5 6 7 8], scale=10}, gShift = Offset{1000}, filter = Scaled{3}
    return ints([(v * 10 + 1000) * 3 for v in [5, 6, 7, 8]])


def case_ifaceparams_entry_block():
    # G = Twice (2x), E = Plus (x + 5), source = Pair{a=40, b=2}
    g, e = (lambda x: 2 * x), (lambda x: x + 5)
    return ints([g(40), e(2), e(g(40 + 2))])


def case_ifaceparams_existential_type():
    # gOp = Adder{amount=10}, S = Halver (x / 2, integers here are non-negative), local = Negator{sign=-1}
    op, s, local = (lambda x: x + 10), (lambda x: x // 2), (lambda x: -x)
    return ints([op(4), s(op(20)), local(s(op(0)))])
