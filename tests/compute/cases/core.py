"""Models of the core family (tests/compute/core-*.slang): the core module's interfaces and generic math,
types of every width, wave intrinsics, HLSL library additions and lexical forms. Computed here, without Facet."""


def u64(x):
    return x & 0xFFFFFFFFFFFFFFFF


def lo(x):
    return x & 0xFFFFFFFF


def hi(x):
    return (u64(x) >> 32) & 0xFFFFFFFF


# ---- generic math over the core interfaces ---------------------------------------------------------------

def case_core_generic_add():
    return floats([7, 4000005, 3.75, 11, 22, 33, -5, 0.75])


def case_core_generic_arithmetic_ops():
    def combine(a, b):
        return tdiv((a + b) * (a - b), b) + trem(a, b)

    def combinef(a, b):
        return (a + b) * (a - b) / b + math.fmod(a, b)

    def combineu(a, b):
        return ((a + b) * (a - b)) // b + a % b
    return ints([combine(17, 5), combine(-17, 5), int(combinef(7.5, 2.5) * 4), -42, int(2.5 * 2),
                 combineu(100, 7), combine(9, -4), 3])


def case_core_generic_comparable():
    def cmp(a, b):
        return (1 if a < b else 0) | (2 if a <= b else 0) | (4 if a > b else 0) | (8 if a >= b else 0) | \
               (16 if a == b else 0) | (32 if a != b else 0)
    return ints([cmp(1, 2), cmp(2, 2), cmp(3.5, -1.0), cmp(4294967295, 1), 9, int(0.5 * 4), cmp(1, 0), 700])


def case_core_generic_conversions():
    return ints([42, 30, 3, -3, 45, 35, -42, 5])


def case_core_generic_float_intrinsics():
    return floats([5.0, 2.0, -3.0, 4.0, 4.0, 1.0, 4.0, 2.5])


def case_core_generic_integer_bits():
    def mix(a, b):
        return (a & b) | ((a ^ b) << 4)
    return ints([mix(12, 10), mix(0xF0, 0x0F) & 0xFFFFFFFF, -64 >> 3, 0x80000000 >> 3, ~5, 0xFFFFFFFF, 8, 32])


def case_core_generic_ranged_value():
    return ints([2147483647, -2147483648, 0xFFFFFFFF, 0, 0x7F7FFFFF, 0xFF7FFFFF, 2147483642, 0xFFFFFFFF])


def case_core_generic_accumulate():
    def sp(x, n):
        s, p = 0, 1
        for _ in range(n):
            s += p
            p *= x
        return s - 1
    return ints([sp(2, 5), sp(-3, 4), int(sp(0.5, 4) * 8), sp(1, 3), sp(10, 3), sp(3, 3), sp(7, 0), sp(1, 8)])


def case_core_generic_struct():
    total = 10 + 21 - 4
    return ints([total, 3, tdiv(total, 3), int((1.5 + 2.5) / 2 * 100), int(4.0 * 2), 3, 4, 2])


def case_core_generic_nested():
    def middle(a, b, c):
        return sorted([a, b, c])[1]
    v = [1 + 1, 4 + 1, 9 + 1]
    return ints([81, int((2.25 + 4.0) * 4), v[0] + v[1] * 10 + v[2] * 100, middle(5, 1, 3), middle(1, 5, 3),
                 middle(3, 5, 1), int(middle(2.5, 0.5, 1.5) * 2), (65536 * 65536 + 1) & 0xFFFFFFFF])


def case_core_generic_builtin_arithmetic():
    return ints([11, 6, int(3.75 * 4), 12, 5, 12, 0, 10])


def case_core_generic_wide_types():
    x = 100000 * 100000 - 1
    y = 0x100000000 * 3 + 7
    return ints([lo(x), hi(x), lo(y), hi(y), int((0.25 * 8 + 0.5) * 100), (2**63 - 1) >> 40, -9 + 100, 5])


# ---- types of every width ---------------------------------------------------------------------------------

def case_core_int64_arithmetic():
    a, b = 3000000000, -7
    p = a * 5
    return ints([lo(p), hi(p), lo(tdiv(p, b)), lo(trem(p, 1000000007)), lo(trem(-p, 1000000007)),
                 lo((a << 3) >> 33), 1, lo(-b * 6)])


def case_core_uint64_arithmetic():
    x = 0xFFFFFFFFFFFFFFFF
    y = u64(x + 2)
    z = (0xDEADBEEF << 32) | 0x12345678
    return ints([lo(y), lo(x >> 36), lo(z), hi(z), lo((z ^ x) >> 48), lo(z // 0x100000000), z % 10,
                 lo(4000000000 * 2 // 3)])


def case_core_int64_vectors():
    bx = 5000000000 * 3 + 1
    by = -5 * 3 + 1
    return ints([lo(bx), hi(bx), lo(by), 1 << 8, 2 << 8, 3 << 8, by + 100, 5000])


def case_core_double_arithmetic():
    import math as m
    return ints([1, int((1.0 / 3.0) * 3000000000.0), 3, int(m.sqrt(2.0) * 1000000000.0), 7, 8, 6, 2000000000])


def case_core_sized_type_names():
    # float2x2(1, 2, 3, 4) has rows (1, 2) and (3, 4): times (1, 1) is (3, 7).
    return ints([2, 5, 6, 200, 5, 7, 4, 6])


def case_core_hex_float_literals():
    return ints([f(2.0 ** -24), f(3.0), f(40.0), 0x7F7FFFFF, f(-0.5), f(1.0), 32, 1024])


def case_core_int64_literals():
    a = 0x123456789
    d = -9000000000
    return ints([hi(a), lo(a), 0xFFFFFFFF, 1, lo(tdiv(d, 1000000000)), lo(trem(d, 1000000000)), 15, 1])


# ---- wave intrinsics: every flag holds on every lane, whatever the lane count --------------------------------

def case_core_wave_lane_basics():
    return ints([15] * 16)


def case_core_wave_active_sum():
    return ints([63] * 16)


def case_core_wave_prefix():
    return ints([63] * 16)


def case_core_wave_min_max_bits():
    return ints([127] * 16)


def case_core_wave_vote_ballot():
    return ints([127] * 16)


def case_core_wave_read_lane():
    return ints([31] * 16)


# ---- HLSL library and lexical forms -------------------------------------------------------------------------

def case_core_select():
    return ints([3, -3, 1, 20, 3, int(0.5 * 10 + 4), 7, 5])


def case_core_asdouble():
    return ints([10, int(math.pi * 1000000000.0), 2, 4, 2**30, 1, 1, 10])


def case_core_dst_lit():
    def lit(l, h, m):
        return [1.0, max(l, 0.0), 0.0 if (l < 0 or h < 0) else h ** m, 1.0]
    l = lit(0.5, 0.5, 2.0)
    back = lit(-0.5, 0.5, 2.0)
    away = lit(0.5, -0.25, 3.0)
    return ints([1000 + 1000 + 30 + 7, int(l[0] * 1000), int(l[1] * 1000), int(l[2] * 1000), int(l[3] * 1000),
                 int(back[1] * 1000 + back[2] * 100), int(away[1] * 1000 + away[2] * 100),
                 int(lit(1.0, 0.5, 3.0)[2] * 1000)])


def case_core_autodiff_modifiers():
    return ints([10, 36, 6, 15, 7, 3, 9, 1])


def case_core_nonuniform_resource_index():
    data = [5, 6, 7, 8]
    return ints([data[3 - t] for t in range(4)] + [t * 2 for t in range(4)])


def case_core_generic_integer_vectors():
    def pack(h, l):
        return (h << 8) | (l & 0xFF)
    return ints([pack(1, 0x1FF), pack(2, 3), pack(-1, 7), pack(0, 0x100), pack(5, 255), pack(3, 4), pack(-2, 1), 9])


def case_core_double_vectors():
    return ints([6, 3, 10, -30, -20, 55, 7, 13])


def case_core_int64_compare_select():
    return ints([1, 1, 1, 1, -1, 1, 1, 2])


def case_core_generic_ranged_wide():
    return ints([0xFFFFFFFF, 0xFFFFFFFF, 0x80000000, 0, 0x7FFFFFFF, 1, 1, 0x7F7FFFFF])


def case_core_wave_divergent():
    return ints([15] * 16)


def case_core_generic_float_vectors():
    return ints([1, 2, 3, 1, 0, 500, 1000, 160])


def case_core_literal_suffixes():
    return ints([f(1.5), f(2.5), 9, 4000000000, 10, 7, f(3.0), 26])


def case_core_generic_inout():
    return ints([42, 6, 5, 6, 15, 5, 15, tdiv(-7, 2) * 10 + (-7 - tdiv(-7, 2))])


def case_core_generic_array_sum():
    return ints([16, 11, 10, 2, 16, 9, -5, -5])


def case_core_double_conversions():
    d = float(9007199254740993)  # the nearest double: 2**53
    i64 = int(d)
    tenth = struct.unpack('<f', struct.pack('<f', 0.1))[0]
    return ints([lo(i64), hi(i64), 8, f(1.0 / 3.0), lo(tdiv(-123456789012, 1000)), 65536,
                 int(tenth * 10000000000.0), 10**15 % 1000000007])


def case_core_half_packing():
    def h(x):
        return struct.unpack('<H', struct.pack('<e', x))[0]
    return ints([h(1.0), h(-2.5), h(0.5), h(65504.0), h(0.0), f(1.0), f(3.0), f(-4.0)])
