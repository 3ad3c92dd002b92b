"""Models of the lead's compute programs (byte-address-typed, array-get-count, conditional-componentwise):
computed here, without Facet."""


def case_byte_address_typed():
    words = [7, f(1.5), f(2.5), 11, 12, f(4.0), f(5.0), f(6.0)]
    record = [7 + 100, f(1.5), f(2.5), 11, 11 + 12, f(4.0), f(5.0), f(6.0)]
    tail = [f(1.5 * 0.5), i(-1), 6, 12, 11, (7 + 100) * 2, 2]
    # offset 96 (n++ read once, n is 2 afterwards), value uint2(2, 7)
    return ints(words + record + tail + [0] + [2, 7])


def case_array_get_count():
    # kTable.getCount() + kTable[2]; a.getCount(); sumAll(a) = (1+2+3)*10 + 3; m.getCount()*10 + m[0].getCount();
    # the count of a generic struct's array field.
    return ints([4 + 3, 3, 63, 25, 6])


def case_conditional_componentwise():
    a = [1, 2, 3]
    b = [x if x > 1 else -x for x in a]
    f_ = [0.5, -1.5, 2.0, -0.25]
    g = [0.0 if x < 0.0 else x * 2.0 for x in f_]
    return ints(b + [int(x * 4) for x in g] + [5, 20] + [1, 9] + [0])


def case_atomic_int64():
    words = []
    for value in [1 + (4 << 32), max(5, 3 << 33), 0x300000009, 7 + 1]:
        words += [value & 0xFFFFFFFF, value >> 32]
    return ints(words)


def case_constant_buffer_resources():
    return ints([v * 3 + w * 7 for v, w in zip([10, 20, 30, 40], [1, 2, 3, 4])])


def case_struct_dataless_globals():
    return ints([7, 5 * 3, 7 * 3 + 5])
