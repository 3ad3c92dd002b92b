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


def case_lexcore_sincos_modf_frexp():
    import math
    out = [milli(math.sin(0.5)), milli(math.cos(0.5))]
    xs = [0.25, 1.0, 2.0]
    out += [milli(sum(math.sin(x) for x in xs)), milli(sum(math.cos(x) for x in xs))]
    out += [75, 2]                       # modf(2.75)
    out += [-50, 25, -1 * 10 + 3]        # modf((-1.5, 3.25)): fractions and whole parts keep x's sign
    out += [50, 4]                       # frexp(8) = 0.5 * 2^4
    out += [75 * 1000 + 75, 2 * 10 + 0]  # frexp(3) = 0.75 * 2^2, frexp(0.75) = 0.75 * 2^0
    out += [1, 1000]                     # ++calls once; sin^2 + cos^2
    out += [-250 - 0]                    # modf(-0.25): -0.25 and -0
    return ints(out)


def msad4(ref, src, acc):
    """D3D's msad4, modelled byte by byte."""
    source = src[0] | (src[1] << 32)
    out = []
    for i in range(4):
        window = (source >> (8 * i)) & 0xFFFFFFFF
        total = acc[i]
        for j in range(4):
            r = (ref >> (8 * j)) & 0xFF
            s = (window >> (8 * j)) & 0xFF
            if r:
                total += abs(r - s)
        out.append(total)
    return out


def case_lexcore_packed_library():
    out = msad4(0x10002030, (0x14253647, 0x0a0b0c0d), (1, 2, 3, 4))
    ub = lambda v, k: (v >> (8 * k)) & 0xFF
    sb = lambda v, k: ub(v, k) - 256 if ub(v, k) >= 128 else ub(v, k)
    out.append(10 + sum(ub(0x01020304, k) * ub(0x05060708, k) for k in range(4)))
    out.append(-3 + sum(sb(0xFF02FE04, k) * sb(0x0106FF08, k) for k in range(4)))
    scale = r32(255.001999)
    out += [int(r32(c * scale)) for c in (1.0, 0.5, 0.25, 0.0)]  # zyxw
    a, b = (True, False, True), (True, True, False)
    mask = lambda bits: sum(1 << k for k, v in enumerate(bits) if v)
    out += [mask([x and y for x, y in zip(a, b)]), mask([x or y for x, y in zip(a, b)])]
    out += [0, 1]
    out.append(7)  # a zero reference masks every byte
    out.append(1)
    out.append(5)  # noise() is 0
    return ints(out)


def case_lexcore_asuint_double():
    import struct as st
    words = lambda d: st.unpack('<II', st.pack('<d', d))
    v0 = st.unpack('<d', st.pack('<II', 0x12345678, 0x40090000))[0]
    return ints([*words(1.5), *words(v0), *words(-2.0)])


def case_lexcore_global_scope_types():
    return ints([10, 11, 3, 2, 1, 40])


def half_round(x):
    """x rounded to IEEE binary16, as a Python float."""
    return struct.unpack('<e', struct.pack('<e', x))[0]


def case_lexcore_half_arithmetic():
    third = half_round(1.0 / 3.0)
    return ints([3375, int(half_round(0.1) * 100000.0), int((1.5 + 2.5 + 3.5) * 10), 1,
                 int((9.0 + 0.5625) * 10000), 3, int(r32(third * 1000000.0)), i(f(-2.5))])


def case_lexcore_small_integers():
    wrap16 = lambda x: ((x + 0x8000) & 0xFFFF) - 0x8000
    wrap8 = lambda x: ((x + 0x80) & 0xFF) - 0x80
    return ints([wrap16(32768), (65535 + 1) & 0xFFFF, (300 * 300) & 0xFFFF, 70000 & 0xFFFF, -15,
                 wrap8(128), (200 + 100) & 0xFF, -3, 255 >> 4, wrap16(-30000) + wrap16(40000)])


def case_lexcore_entry_texture_params():
    # Slang's harness gradient, 4 texels wide: the red byte is int(x / 3 * 255) (in float32), as unorm.
    byte = [int(r32(r32(x / r32(3.0)) * 255.0)) for x in range(4)]
    value = [r32(b * r32(1.0 / 255)) for b in byte]
    scaled = lambda v: int(round(v * 510.0))
    return ints([scaled(value[1]), scaled(value[2]), scaled(value[3]), scaled(value[1]),
                 scaled(value[0]), scaled(value[2]), scaled(value[3]), scaled((value[0] + value[1]) / 2)])
