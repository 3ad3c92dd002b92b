#!/usr/bin/env python3
"""Expected outputs of the compute corpus, computed here, independently of Facet.

Each `case_NAME` function models what NAME.slang writes to its `out` buffers and returns the 32-bit words in
order (or, for a file with a //TEST line, the exact text facet-run prints then: Slang's harness text).
`python3 expected.py` rewrites every NAME.expected (one uppercase 8-digit hex word per line); with --check it
only compares them. Either fails when a .slang file has no model or a model has no .slang file. Inputs are chosen so every float result is exact in
binary32 (or the shader rounds it to an integer first), so both drivers agree bit for bit.
"""
import math
import os
import runpy
import struct
import sys


def f(x):
    """The binary32 bits of x (rounded to nearest)."""
    return struct.unpack('<I', struct.pack('<f', x))[0]


def r32(x):
    """x rounded to binary32, for intermediate results the shader keeps in a float."""
    return struct.unpack('<f', struct.pack('<f', x))[0]


def i(x):
    """A signed or unsigned integer as its 32-bit two's complement word."""
    return x & 0xFFFFFFFF


def ints(values):
    return [i(v) for v in values]


def floats(values):
    return [f(v) for v in values]


def tdiv(a, b):
    """C / HLSL integer division: truncates toward zero."""
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b >= 0) else -q


def trem(a, b):
    """C / HLSL remainder: the sign of the dividend."""
    return a - tdiv(a, b) * b


def matmul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(len(b))) for c in range(len(b[0]))] for r in range(len(a))]


# ---- HLSL base: arithmetic, vectors, matrices -------------------------------------------------------------

def case_int_arithmetic():
    a, b, c, d = 7, -7, 100, -3
    return ints([a + b, a - c, a * d, tdiv(c, a), tdiv(c, d), tdiv(b, 2), -c, trem(c, a)])


def case_int_remainder_negative():
    return ints([trem(-7, 7), trem(-7, 3), trem(-3, -3)])


def case_uint_arithmetic():
    big = 0xFFFFFFF0
    return ints([big + 0x20, -1, big // 16, big % 7, 65536 * 65537, 15])


def case_float_arithmetic():
    a, b, c, d = 1.5, -2.25, 8.0, 0.5
    return floats([a + b, a - c, b * c, c / d, -a * d + c, (a + b) * (c - d) / 2.0])


def case_vector_arithmetic():
    a = [1, 2, 3, 4]
    b = [0.5, -1, 2, 8]
    return floats([x + y for x, y in zip(a, b)] + [x * y for x, y in zip(a, b)] +
                  [2 * x - y / 2 for x, y in zip(a, b)])


def case_vector_constructors():
    a = [1, 2, 3, 4]
    b = [5, 1, 2, 6]
    c = [7, 8, 9, 10]
    d = [11, 12, 13]
    e = [1, 2, 21, 22]
    return ints([a[0], a[3], b[1], b[3], c[2], c[3], d[0], d[2], e[2], e[3], 15, 10])


def case_swizzle_read():
    v = [1, 2, 3, 4]
    return ints([4, 1, 1, 2, 3, 1, 2, 3, 9, 41, 1 * 3 + 2 * 4, v[3] + v[0]])


def case_swizzle_write():
    v = [7, 9 + 1, 5, 0 + 1]
    u = [3, 2, 1, 4]
    return ints(v + u)


def case_matrix_vector_mul():
    m = [[1, 2, 3], [4, 5, 6], [7, 8, 10]]
    v = [1, -1, 2]
    mv = [sum(m[r][k] * v[k] for k in range(3)) for r in range(3)]
    vm = [sum(v[k] * m[k][c] for k in range(3)) for c in range(3)]
    return floats(mv + vm)


def case_matrix_matrix_mul():
    c = matmul([[1, 2, 3], [4, 5, 6]], [[7, 8], [9, 10], [11, 12]])
    return floats([c[0][0], c[0][1], c[1][0], c[1][1]])


def case_matrix_elementwise():
    a = [[1, 2], [3, 4]]
    b = [[5, 6], [7, 8]]
    p = [[a[r][c] * b[r][c] for c in range(2)] for r in range(2)]
    s = [[a[r][c] + 2 * b[r][c] for c in range(2)] for r in range(2)]
    return floats([p[0][0], p[0][1], p[1][0], p[1][1], s[0][1], s[1][0], 3, 4])


def case_matrix_write():
    return floats([1, 2, 3, 0, 5, 0, 4, 0, 9])


# ---- HLSL base: conversions, integer and logical operators -------------------------------------------------

def case_conversions():
    return ints([2, -2, 3000000000, f(-5.0), -5, 1, 11, f(3.5)])


def case_implicit_promotion():
    return ints([f(3.5), 7, f(1.5), f(7.0), 9, f(8.0)])


def case_shifts():
    n, u = -256, 0x80000000
    return ints([3 << 4, n >> 4, u >> 4, 1 << 31, (n << 2) >> 3, (u >> 31) << 3])


def case_bitwise_ops():
    a, b = 0xF0F0, 0x0FF0
    return ints([a & b, a | b, a ^ b, ~a, (-1 ^ 0x0F) & 0xFF])


def case_comparison_logical():
    out = []
    for v in range(8):
        lt, ge, eq, ne = v < 3, v >= 5, v == 4, v != 0
        bits = lt * 1 | ge * 2 | eq * 4 | ne * 8
        bits |= 16 if (lt and ne) else 0
        bits |= 32 if (eq or ge) else 0
        bits |= 64 if not lt else 0
        out.append(bits)
    return ints(out)


def case_short_circuit():
    out = []
    for v in range(4):
        calls = 0
        if v & 1:
            calls += 1  # bump runs only when the left operand is true
            calls += 10
        if v & 2:
            calls += 100  # bump is skipped
        else:
            calls += 1  # bump runs and returns false
        out.append(calls)
    return ints(out)


def case_compound_assignment():
    x = 10
    out = []
    for op in [lambda x: x + 5, lambda x: x - 3, lambda x: x * 4, lambda x: tdiv(x, 5), lambda x: trem(x, 7),
               lambda x: x << 3, lambda x: x >> 1, lambda x: x & 6, lambda x: x | 9, lambda x: x ^ 3]:
        x = op(x)
        out.append(x)
    return ints(out)


def case_increment_decrement():
    return ints([5, 5, 7, 7, 5, 31])


def case_operator_precedence():
    return ints([14, 10, 8, (1 + 2) << 3, (6 & 3) | (8 ^ 12), 8])


def case_literals():
    return ints([0xDEADBEEF, 4000000000, f(1.5), f(250.0), f(0.125), 0x80000000])


# ---- HLSL base: statements ---------------------------------------------------------------------------------

def case_if_else_chain():
    def classify(v):
        if v < 2:
            return 1
        if v < 4:
            return 20 if v == 2 else 30
        if v == 4:
            return 4
        return v * 100 + (1 if v > 6 else 0)
    return ints([classify(v) for v in range(8)])


def case_for_loops():
    return ints([sum(range(1, 11)), 54321, sum(y * 4 + x for y in range(3) for x in range(4)), 8])


def case_while_loops():
    def steps(n):
        s = 0
        while n != 1:
            n = n // 2 if n % 2 == 0 else 3 * n + 1
            s += 1
        return s
    return ints([steps(v * 3 + 3) for v in range(4)])


def case_do_while():
    out = []
    for v in range(4):
        count, value = 0, 1
        while True:
            value *= 2
            count += 1
            if not count < v:
                break
        out.append(value)
    return ints(out)


def case_switch_statement():
    table = {0: 100, 1: 201, 2: 202, 3: 43, 4: 40, 6: 36}
    return ints([table.get(v, -1) for v in range(8)])


def case_break_continue():
    pairs = sum(1 for a in range(5) for b in range(a + 1) if b != 1)
    return ints([25, 8, pairs, 1 + 2 + 4 + 5 + 6])


def case_early_return():
    out = []
    for v in range(4):
        m = next(x for x in range(10 + v, 1000) if x % 3 == 0)
        out.append(m if m % 2 == 0 else 7)
    return ints(out)


# ---- HLSL base: structs, functions, arrays, declarations ---------------------------------------------------

def case_struct_basics():
    return ints([3, 10, 4, 3 + 5, 4 - 5])


def case_struct_nested():
    area = (4 - 1) * (1.5 - -1)
    return floats([area, 1.5, 100 + -1, area * 0.25])


def case_member_functions():
    return ints([12, 14, 12 * 9, 1])


def case_mutating_methods():
    return ints([12, 2, 13, 2])


def case_static_members():
    return ints([2 * 8 + 3, 3 * 8 + 7, 32, 4])


def case_constructors():
    def reduced(n, d):
        g = math.gcd(n, d)
        return [n // g, d // g]
    return ints([6, 1] + reduced(12, 18) + reduced(35, 14))


def case_initializer_lists():
    return ints([3, 30, 4, 6, 9, 19, 3, 3])


def case_local_arrays():
    out = []
    for t in range(4):
        sq = [v * v for v in range(8)]
        sq[t + 1] += 100
        out.append(sq[t] + sq[t + 1] + sq[7 - t])
    return ints(out)


def case_arrays_of_structs():
    return ints([((t + 1) * 10 + 5) * 100 + (3 - t) + 1 for t in range(4)])


def case_arrays_as_parameters():
    a = [3, 4, 5, 6]
    first = sum(a)
    d = [2 * v for v in a]
    return ints([first, a[0], d[3], sum(d), d[1] + -1])


def case_multidimensional_arrays():
    m = [[r * 10 + c for c in range(3)] for r in range(2)]
    return ints([m[1][2], sum(m[0]), sum(m[1]), 32])


def case_typedef_typealias():
    return ints([4 + 2 * 3, 5 + 7, 8 * 9, 3 * 4 - 2])


def case_static_const():
    table = [11, 22, 33, 44]
    return ints([table[3 - v] + (7 * 3 + 1) * v + 2 for v in range(4)])


def case_global_static_variables():
    return ints([v + 10 + 20 + 30 for v in range(4)])


def case_enums():
    return ints([1, 6, 3 + 6 * 10, 20, 2, 4])


def case_namespaces():
    return ints([15, 16, 42, 36])


def case_out_parameters():
    return ints([tdiv(47, 6), trem(47, 6), -2, 9, 1])


def case_inout_parameters():
    return ints([2, 1, 25, 108])


def case_default_arguments():
    def combine(a, b=10, c=100):
        return a + b * 2 + c * 3
    return ints([combine(1), combine(1, 2), combine(1, 2, 3), combine(combine(0, 0, 0), 0)])


def case_overloading():
    return ints([1, 2, 3, 4, 15, 6])


def case_scopes_shadowing():
    return ints([1, 50, 0 + 1 + 2 + 10 + 11])


def case_thread_ids():
    out = [0] * 8
    for z in range(2):
        for y in range(2):
            for x in range(2):
                linear = x + 2 * y + 4 * z
                out[linear] = linear * 1000 + z * 100 + y * 10 + x
    return ints(out)


def case_explicit_casts():
    return ints([7, f(-1.5), -3, 1 - 10 + 200 + 1000, f(0.75)])


# ---- intrinsics -------------------------------------------------------------------------------------------

def case_dot_cross():
    a, b = [1, 2, 3], [4, -5, 6]
    c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    return floats([sum(x * y for x, y in zip(a, b)), 25, 10] + c)


def case_dot_int():
    return ints([4 - 10 - 18, 49 + 64])


def case_length_normalize_distance():
    return ints([5000, 7000, 7000, 2000, 3000, 1000])


def case_lerp_saturate_clamp():
    return floats([4, 2, 2, 1, 0, 0.375, 5, 0 + 2 * 10 + 4 * 100])


def case_min_max():
    return ints([f(-2.5), f(1.5), -7, -3, 5, 0xFFFFFFF0, 1 + 2 * 10 - 10 * 100 + 2000, f(24.0)])


def case_abs_sign():
    return ints([17, 17, f(2.5), -1, 0, 1, -1, 99])


def milli(x):
    """round(x * 1000) as the shader computes it (halfway cases do not occur in these inputs)."""
    v = x * 1000
    assert abs(v - round(v)) < 0.45, v
    return int(round(v))


def case_pow_exp_log():
    return ints([1024, milli(3.0), milli(math.e), milli(math.log(10)), milli(5.0), 4 + 9 * 10 + 2 * 100])


def case_exp2_log2():
    return ints([32, 250, 10, -3, 300])


def case_sqrt_rsqrt_rcp():
    return ints([12, milli(math.sqrt(2)), 250, 125, 35])


def case_trigonometry():
    pi = 3.14159265
    return ints([milli(math.sin(pi / 6)), milli(math.cos(pi / 3)), milli(math.tan(pi / 4)), milli(math.asin(1)),
                 milli(math.acos(0)), milli(math.atan(1)), milli(math.atan2(1, -1)),
                 milli(math.sin(-pi / 2) + math.cos(pi))])


def case_floor_ceil_frac_round():
    return floats([2, -3, 3, -2, 0.25, 0.75, 2, -4, -4, -2])


def case_fmod():
    return floats([math.fmod(5.5, 2), math.fmod(-5.5, 2), math.fmod(5.5, -2),
                   math.fmod(7.25, 1) + math.fmod(-0.75, 0.5)])


def case_step_smoothstep():
    def smooth(e0, e1, x):
        t = min(max((x - e0) / (e1 - e0), 0), 1)
        return t * t * (3 - 2 * t)
    return floats([0, 1, 1, smooth(0, 1, -1), smooth(0, 1, 0.5), smooth(2, 4, 5), smooth(0, 4, 1)])


def case_reflect_refract():
    def refract(i, n, eta):
        d = sum(a * b for a, b in zip(n, i))
        k = 1 - eta * eta * (1 - d * d)
        if k < 0:
            return [0, 0, 0]
        return [eta * a - (eta * d + math.sqrt(k)) * b for a, b in zip(i, n)]
    s = math.sqrt(2)
    bent = refract([1 / s, -1 / s, 0], [0, 1, 0], 1 / 1.5)
    l = math.sqrt(1.04)
    total = refract([1 / l, -0.2 / l, 0], [0, 1, 0], 1.5)
    return ints([1, 1, -1000, milli(bent[0]), milli(bent[1]), milli(total[0]),
                 milli(math.sqrt(sum(v * v for v in total)))])


def det(m):
    if len(m) == 1:
        return m[0][0]
    return sum((-1) ** c * m[0][c] * det([row[:c] + row[c + 1:] for row in m[1:]]) for c in range(len(m)))


def case_transpose_determinant():
    m = [[1, 2, 3], [4, 5, 6]]
    t = [[m[c][r] for c in range(2)] for r in range(3)]
    return floats([v for row in t for v in row] + [det([[3, 8], [4, 6]]), det([[2, 0, 1], [1, 3, 2], [1, 1, 2]]),
                   det([[1, 0, 2, 0], [0, 1, 0, 3], [2, 0, 1, 0], [0, 0, 0, 2]])])


def case_any_all():
    return ints([1, 0, 1, 0, 1, 1])


def case_bit_casts():
    return ints([0x3F800000, 0x40C90FDB, 0xC0000000, f(0.75), f(0.5) ^ f(-4.0), 6])


def case_bit_counting():
    def reverse(v):
        return int(f'{v:032b}'[::-1], 2)
    return ints([bin(0xF0F00001).count('1'), 0, 0x12345 .bit_length() - 1, 6, reverse(1), reverse(0xF00F),
                 0xFFFFFFFF, 32])


def case_mad_and_misc():
    return floats([10, 2.5 + 4.5 + 6.5, 4.5])


def case_interlocked_add():
    return ints([sum(range(1, 9)), 8] + [1] * 8)


def case_interlocked_min_max():
    v = [t * 7 - 20 for t in range(8)]
    u = [t * 3 + 5 for t in range(8)]
    return ints([min(v), max(v), min(-1, min(v)), max(0, max(v))] + [min(u), max(u)])


def case_interlocked_bitwise():
    bits = [1 << (t * 2) for t in range(8)]
    x = 0
    for b in bits:
        x ^= b | 1
    return ints([sum(bits), 0xFFFFFFFF & ~sum(bits), x])


def case_interlocked_exchange():
    return ints([1, 7, 7 * 5, 1])


def case_groupshared_barrier():
    return ints([(t * t + 1) * 100 + ((t + 1) % 8) ** 2 for t in range(8)])


def case_groupshared_reduction():
    return ints([sum(t * 3 + 1 for t in range(16)), sum(range(16))])


def case_vector_intrinsics_componentwise():
    v = [-1.5, 0.25, 2.75, -0.5]
    return floats([math.floor(x) + abs(x) + max(x, 0) + min(max(x, 0), 1) + (1 if x >= 0 else 0) for x in v])


# ---- buffers ----------------------------------------------------------------------------------------------

def case_structured_buffer_read():
    v = [1, 2, 3, 4, 5, 6, 7, 8]
    return floats([v[t] * v[7 - t] for t in range(4)])


def case_rw_structured_buffer_inplace():
    return ints([v * 2 + t + 1 for t, v in enumerate([10, 20, 30, 40])])


def case_structured_buffer_of_structs():
    samples = [(1, 0.5, 0.25), (2, 1.5, 2.0), (3, -1.0, 4.0), (4, 8.0, 0.125)]
    return floats([n * u * v for n, u, v in samples])


def case_rw_structured_buffer_of_structs():
    out = []
    for t in range(3):
        out += [f(t), f(2 * t), f(-0.5), 0xA0 + t]
    return out


def case_structured_buffer_vectors():
    out = []
    for v in ([1, 2, 3, 4], [-1, -2, -3, -4]):
        out += [int(v[3] * 10) + v[0], int(v[2] * 10) + v[1]]
    return ints(out)


def case_structured_buffer_getdimensions():
    return ints([12, 4, 4, 8])


def case_byte_address_load():
    words = list(range(1, 13))
    at = lambda byte: words[byte // 4]
    return ints([at(8), at(16) * 10 + at(20), at(4) * 100 + at(8) * 10 + at(12), sum(words[8:12]), at(44),
                 at(44) - at(32)])


def case_byte_address_store():
    words = [0x11, 0x21, 0x22, 0x31, 0x32, 0x33, 0x41, 0x42, 0x43, 0x44]
    return ints(words + [words[4] + 0x100, f(1.5)])


def case_byte_address_interlocked():
    return ints([8, 0, 100 + sum(range(8)), 8])


def case_several_buffers():
    a, b = [1, 2, 3, 4], [10, 20, 30, 40]
    return ints([x + y for x, y in zip(a, b)] + [a[t] * b[3 - t] for t in range(4)])


def case_buffer_as_parameter():
    v = [5, 6, 7, 8]
    return ints([v[t] + v[(t + 1) % 4] for t in range(4)])


def case_object_form_buffers():
    v = [3, 1, 4, 1, 5, 9, 2, 6]
    return ints([max(v[2 * t], v[2 * t + 1]) * 10 + min(v[2 * t], v[2 * t + 1]) for t in range(4)])


# ---- cbuffer, ConstantBuffer<T>, uniforms -----------------------------------------------------------------

def case_cbuffer_basic():
    return ints([t * 3 - 4 for t in range(4)])


def case_cbuffer_std140_layout():
    return floats([1, 2, 3, 4, 5, 6, 7, 8, 9])


def case_cbuffer_struct_member():
    return ints([11, 22, 33, 44])


def case_cbuffer_matrix():
    m = [[1, 2, 3], [0, 1, 0], [-1, 0, 2]]
    v = [4, 5, 6]
    return floats([sum(m[r][k] * v[k] for k in range(3)) for r in range(3)] + [m[0][1], m[2][0], m[1][1]])


def case_cbuffer_float4x4():
    m = [[1, 0, 0, 10], [0, 2, 0, 20], [0, 0, 3, 30], [0, 0, 0, 1]]
    return floats([sum(row) for row in m] + [sum(m[r][c] for r in range(4)) for c in range(4)])


def case_cbuffer_vector_array():
    colors = [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12]]
    return floats([c[2] + c[3] for c in colors])


def case_two_cbuffers():
    return ints([100 + 7 * t for t in range(4)])


def case_constant_buffer_generic():
    return floats([v * 3 for v in [0.5, 1.0, 2.0, 4.0]])


def case_uniform_field_path():
    return ints([5, 3, 4, 0, 7])


def case_global_uniforms():
    return floats([t * 3 + (0.5 if t % 2 == 0 else -1.5) + 4 for t in range(4)])


def case_cbuffer_member_by_name():
    return ints([2 * 10 + 9, 9 - 2])


def case_entry_point_uniform():
    return ints([t * 5 for t in range(4)])


# ---- ParameterBlock<T> ------------------------------------------------------------------------------------

def case_parameter_block_uniforms():
    return floats([t * 2.5 + (5 - 3) for t in range(4)])


def case_parameter_block_with_buffers():
    v = [1, 2, 3, 4]
    return ints([v[3 - t] * 3 for t in range(4)])


def case_parameter_block_raw_words():
    return floats([b * 6 for b in [1, 2, 3]])


def case_parameter_block_field_path():
    return floats([4 + 0, 0.5 + 0, 1.5 * 2.5])


def case_parameter_block_nested_objects():
    return ints([1, 2, 7, 40, 20])


def case_parameter_block_two_blocks():
    a, b = [1, 2, 3, 4], [5, 6, 7, 8]
    return ints([100 + a[t] * 10 + b[t] * 2 for t in range(4)])


def case_parameter_block_entry_parameter():
    return ints([t * 7 + 1 for t in range(4)])


def case_parameter_block_generic_struct():
    return floats([v * 3 for v in [1, 2, 3, 4]])


def case_parameter_block_generic_material():
    return floats([(t + 0.5) * 4 for t in range(4)])


def case_parameter_block_as_value():
    values = [1, 2, 3, 4]
    return ints([v * 3 + v * 3 * 100 + 10 * 1000 + 10 + 3 * 100000 for v in values])


def case_parameter_block_nested_struct_buffers():
    return ints([v << 2 for v in [9, 8, 7, 6]])


def case_parameter_block_constant_buffer_field():
    return floats([t * 1.5 + 2 + 10 for t in range(4)])


def case_parameter_block_nested_block():
    return ints([40 + 3 * t for t in range(4)])


# ---- Slang mechanisms: generics, interfaces, associated types, extensions, value parameters, modules -------

def case_generic_function_bound():
    return ints([10, 28, 38, 5 * 14])


def case_generic_explicit_arguments():
    return ints([7, 11, 77])


def case_generic_multiple_parameters():
    return ints([2 + 40, 80, (40 + 2) * 3])


def case_generic_struct():
    a = sum(range(1, 5))
    bx, by = 1 + 2 + 2, 1 + 3 + 3
    return ints([a * 100 + 4, (bx + by) * 100 + 2, a, by])


def case_generic_struct_two_parameters():
    return ints([3, 9, 50, 30])


def case_generic_interface():
    return ints([sum(v * v for v in range(4)), 9, 144])


def case_interface_static_method():
    return ints([sum(range(1, 11)), math.factorial(5), 1 + 41])


def case_interface_inheritance():
    return ints([6, 24, 7])


def case_multiple_conformances():
    return ints([7, 512, 7 * 1000 + 512])


def case_associated_type():
    return ints([5 + 10 + 15, 100 + 200, 50])


def case_associated_type_nested_struct():
    return ints([3 ** 4, 9, 1])


def case_this_type():
    return ints([3, 0, 3, 0])


def case_extension_methods():
    return ints([5, 1, 1 * 100 + 10])


def case_extension_conformance():
    return ints([30 + 12, 30])


def case_extension_interface():
    return ints([60 - 2, 1000 - 5, 10])


def case_generic_value_array_size():
    return ints([10 + 20 + 30, 10 + 20 + 30 + 40 + 50, 3 * 10 + 5])


def case_generic_value_function():
    return ints([6, 150, 55])


def case_generic_value_vector():
    return floats([3, 7, -0.5, 1.5])


def case_generic_value_default():
    items, head = [0] * 4, 0
    for v in range(1, 7):
        items[head] = v
        head = (head + 1) % 4
    small = [0, 0]
    h = 0
    for v in [7, 8, 9]:
        small[h] = v
        h = (h + 1) % 2
    return ints([items[0] * 1000 + items[1] * 100 + items[2] * 10 + items[3], head, small[0] * 10 + small[1]])


def case_light_array_pair():
    def point(albedo, position, intensity, p):
        return albedo * 1.0 * intensity / (1.0 + abs(p - position))

    def directional(albedo, intensity):
        return albedo * 0.5 * intensity

    def array(albedo, p):
        return sum(point(albedo, float(k), 6.0, p) for k in range(3))

    return floats([directional(0.5, 2.0) + array(0.5, 1.0), directional(1.0, 2.0), array(1.0, 3.0),
                   directional(2.0, 1.0) + directional(2.0, 3.0)])


def case_generic_method_in_struct():
    return ints([5, 45 + 5])


def case_import_module():
    return ints([1 + 5 + 5, 2 * 3 * 3, 64])


# ---- more: preprocessor, #include, re-exported imports, matrices, vectors, block layouts, buffer arrays ------

def case_preprocessor_macros():
    return ints([6 * 2, 2, 42, 25])  # __LINE__ of the line that writes outputBuffer[3]


def case_include_file():
    return ints([3 * t + 100 for t in range(4)])


def case_import_exported():
    return ints([49, 27, 9 + 2 + 2])


def case_matrix_in_buffer():
    c = matmul([[1, 2], [3, 4]], [[0.5, 0], [0, 2]])
    return floats([c[0][0], c[0][1], c[1][0], c[1][1]])


def case_matrix_constructors():
    m = [[1, 2, 3], [4, 5, 6]]
    return floats([2 * m[0][2], 2 * m[1][0], m[1][2], 8, m[0][0] + m[1][2], sum(x * y for x, y in zip(m[0], m[1]))])


def case_uint_vector_bitwise():
    a = [0xF0, 0x0F, 0xFF, 0x100]
    b = [0x3C, 0x3C, 0x01, 0x001]
    shifts = [1, 2, 3, 4]
    return ints([((x & y) | (x ^ y)) + (x << k) - (y >> 1) for x, y, k in zip(a, b, shifts)])



def case_constant_buffer_object_form():
    return ints([int(2.5 * 4), 1, -2 * 10 + 3, 4])


def case_parameter_block_std140_offsets():
    return floats([6, 1, 2, 3, 0.5, 4, 8])


def case_vector_dynamic_index():
    m = [[1, 2, 3, 4], [5, 6, 7, 8]]
    return ints([(10 * (t + 1) + 1) + m[1][t] * 100 + m[t % 2][3 - t] * 1000 for t in range(4)])



def case_int_matrix():
    a = [[1, 2], [3, 4]]
    return ints([a[0][0] * 3 - 1, a[1][1] * 3 - 1, 1 * 5 + 2 * -1, 3 * 5 + 4 * -1, 8 * 3, 3 - 2])



def case_buffer_array():
    a, b = [1, 2, 3, 4], [10, 20, 30, 40]
    return ints([a[t] + b[3 - t] for t in range(4)])


# ---- the writer -------------------------------------------------------------------------------------------

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    models = {name[len('case_'):].replace('_', '-'): fn for name, fn in globals().items()
              if name.startswith('case_')}
    # cases/*.py hold the models of one feature family each (they see this file's helpers: f, ints, ...).
    cases = os.path.join(here, 'cases')
    for file in sorted(os.listdir(cases)) if os.path.isdir(cases) else []:
        if not file.endswith('.py'):
            continue
        family = runpy.run_path(os.path.join(cases, file), init_globals=dict(globals()))
        for name, fn in family.items():
            if not name.startswith("case_") or name in globals():
                continue
            key = name[len('case_'):].replace('_', '-')
            if key in models and models[key] is not fn:
                print(f'{name} is defined twice ({file})', file=sys.stderr)
                return 1
            models[key] = fn
    sources = {name[:-len('.slang')] for name in os.listdir(here) if name.endswith('.slang')}
    problems = [f'{name}.slang has no case_ model' for name in sorted(sources - models.keys())]
    problems += [f'case for {name} has no {name}.slang' for name in sorted(models.keys() - sources)]
    check = '--check' in sys.argv[1:]
    for name in sorted(models.keys() & sources):
        words = models[name]()
        if isinstance(words, str):
            # The exact text facet-run prints for a file with a //TEST line (Slang's harness text).
            text = words
        else:
            assert all(0 <= w <= 0xFFFFFFFF for w in words), name
            text = ''.join(f'{w:08X}\n' for w in words)
        path = os.path.join(here, name + '.expected')
        if check:
            current = open(path).read() if os.path.exists(path) else None
            if current != text:
                problems.append(f'{name}.expected is not what case_{name.replace("-", "_")} computes')
            continue
        with open(path, 'w') as out:
            out.write(text)
    for problem in problems:
        print(problem, file=sys.stderr)
    print(f'{len(models.keys() & sources)} expected files {"checked" if check else "written"}')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
