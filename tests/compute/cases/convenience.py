"""Models of the convenience-*.slang programs: the conveniences of Slang's user guide chapter 3 (declaration
blocks, user-defined attributes, explicit operator() calls). Each models what its shader computes."""


def case_convenience_ignored_block():
    helper = lambda: 7           # the __ignored_block's helper (1000) does not exist
    k_base = 30
    file_local = lambda x: x * 3
    pair = (4, 5)
    return ints([helper(), k_base + 1, pair[0] * 10 + pair[1], file_local(14), 21 * 2, file_local(helper())])


def case_convenience_user_attributes():
    scaled = lambda weight, count: int(weight * 4.0) + count   # the attributes change nothing
    return ints([12, int(0.5 * 10.0), scaled(0.5, 5), 3 * scaled(1.0, 1)])


def case_convenience_operator_call():
    factor = 3
    one = lambda v: v * factor
    two = lambda a, b: a * factor + b
    out = [one(5), one(7), two(2, 9)]
    factor += 4
    out.append(one(6) + one(1))
    offset = lambda x: x + 100
    out += [offset(factor), offset(two(1, 1))]
    return ints(out)


def case_convenience_reinterpret():
    import struct as st
    bits = lambda x: st.unpack('<I', st.pack('<f', x))[0]
    words = [(-5) & 0xFFFFFFFF, bits(1.5), bits(-2.0), 0xDEADBEEF]
    out = list(words)
    out.append(words[1] ^ 1)
    mixed = words[1:4]                       # x, y[0], y[1]
    out += [mixed[0], mixed[1], (mixed[2] + 1) & 0xFFFFFFFF]
    out.append(0 + 0 + 7)                    # Wide's tail is past Mixed's 3 words: zero
    signed_c = words[3] - (1 << 32)          # 0xDEADBEEF as an int
    out.append((signed_c >> 28) & 0xFFFFFFFF)
    out.append(-5 + 100)
    out.append(int(1.5 * -2.0 * 4.0 + 100.0))
    return [w & 0xFFFFFFFF for w in out]
