"""Models of the resources family (tests/compute/resources-*.slang): combined texture-samplers and the other
resource types of issue 12. Computed here, without Facet: a texture of `content=one` reads 1.0 in every
channel wherever it is sampled, one of `content=zero` 0.0."""


def case_resources_sampler2d():
    thousandths = lambda v: int(round(v * 1000))
    return ints([
        thousandths(4.0),                      # a.x + a.y + a.z + a.w of ones
        thousandths(1 * 100 + 2 * 10 + 3),     # zeros + (1, 2, 3)
        thousandths(7.0),                      # single * 7
        thousandths(3.0),                      # SampleGrad of ones
        thousandths(5.0),                      # Load of ones
        thousandths(9.0),                      # single[...]
        thousandths(0.5),                      # zeros[...] + 0.5
        4 * 100 + 4,                           # ones is 4x4
        8 * 100 + 8,                           # zeros is 8x8
        2 * 100 + 2 * 10 + 1,                  # single: 2x2, one level
        16,                                    # 8.0 + 8.0
        thousandths(2.0),                      # SampleLevel with an offset, of ones
    ])


def case_resources_sampler2d_fields():
    return ints([
        300,          # albedo (1.0) * scale (3.0) * 100
        17,           # mask is zero
        10 + 5,       # extra.tex (1.0) * 10 + bias
        40,           # brightness of albedo * 40
        8 * 10 + 4,   # widths: extra.tex 8, albedo 4
        6,            # Load of ones * 6
    ])


def case_resources_raytracing_unreached():
    # DXR's values: RAY_FLAG_FORCE_OPAQUE 0x1, CULL_BACK_FACING_TRIANGLES 0x10, SKIP_PROCEDURAL_PRIMITIVES 0x200,
    # ACCEPT_FIRST_HIT_AND_END_SEARCH 0x4, CULL_NON_OPAQUE 0x80; HIT_KIND_TRIANGLE_BACK_FACE 0xFF.
    return ints([0x1 | 0x10 | 0x200, int(-(3.0 + -1.0 * 10.0)), 2, 0xFF, 0x4 + 0x80])


def case_resources_typed_buffer():
    floats = [1.5, 2.5, -4.0, 8.0]
    uints = [7, 11, 13, 17, 19, 23]
    ints_ = [-3, 5, -9, 2]
    vectors = [[1.0, 2.0, 3.0, 4.0], [5.0, 6.0, 7.0, 8.0]]
    counters = [c + uints[t] * 2 for t, c in enumerate([100, 200, 300, 400])]  # each thread updates its texel
    v = vectors[1]
    out = [int(floats[1] * 10), int(floats[2] * 10), uints[5] + uints[0], ints_[2] * ints_[1],
           int(v[0] * 1000 + v[1] * 100 + v[2] * 10 + v[3]), counters[3]]
    counters[0] += 5
    out.append(counters[0])
    c1 = [x * 2 for x in vectors[0]]
    out.append(int(c1[3] * 10 + c1[0]))
    out += [4, 6, 2, 2 * 10 + 0]
    return ints(out)


def case_resources_unorm():
    def unorm8(x):  # float to an 8-bit unorm texel and back, as the shader's bytes() sees it (no ties here)
        return int(math.floor(min(max(x, 0.0), 1.0) * 255.0 + 0.5))
    a = [unorm8(x) for x in (0.25, 1.5, -0.25, 0.2)]
    word = 0x40FF8000
    p = [(word >> (8 * i)) & 0xFF for i in range(4)]  # little-endian bytes: r, g, b, a
    q = [unorm8(x) for x in (1.0, 0.0, 0.25, 2.0)]
    return ints(a + [4 * 255] + p + [q[0] * 1000000 + q[1] * 1000 + q[2], q[3], 0])
