# Models of the `lexcore` family (lexical forms, the rest of HLSL's intrinsic library, system values):
# tests/compute/lexcore-*.slang.


def case_lexcore_keyword_names():
    inout, in_ = 4, 7
    out = in_ * 3
    port_in, port_out = 5, -2
    return ints([inout * 10 + in_, out, port_in + port_out, in_ * 2, inout + 1, port_in * port_out])


def case_lexcore_global_scope():
    gscale = lambda x: x * 100
    oscale = lambda x: x * 2
    both = oscale(2) + gscale(2) + 1 * 1000 + 9 * 10000
    n = 5
    return ints([gscale(3), both, gscale(1) + (1 + n), oscale(4), 9, 1 + 7])
