"""Models of the runinputs-* programs: Slang's compute-test inputs as facet-run reads them (the object form with
named fields and arrays, raw ubuffer words, textures with the content Slang's harness generates, samplers,
//TEST-line options, -output-using-type text). The texture content below follows Slang's harness
(tools/render-test/shader-input-layout.cpp, generateTextureDataRGB8 / generateTextureData), written here
from its description: RGBA8 texels (zero, all bits set, a chessboard of halves, a gradient of x, y, z), each
float-format channel the byte times float32(1/255), half formats that rounded to binary16."""
import struct


def _f32(x):
    return struct.unpack('<f', struct.pack('<f', x))[0]


def _half(x):
    """x rounded to binary16 and back (as a half texture holds it)."""
    return struct.unpack('<e', struct.pack('<e', x))[0]


def _texel(content, x, y, z, size):
    """Slang's RGBA8 word of texel (x, y, z) of a level `size` texels wide."""
    if content == 'zero':
        return 0
    if content == 'one':
        return 0xFFFFFFFF
    if content == 'gradient':
        def channel(v):
            # (unsigned char)(v / float(size - 1) * 255.0f), computed in float32
            return int(_f32(_f32(v / _f32(size - 1)) * 255.0)) if size > 1 else 0
        return 0xFF000000 + channel(x) + (channel(y) << 8) + (channel(z) << 16)
    if content == 'chessboard':
        half = size >> 1
        sig = (x < half) ^ (y < half) ^ (z < half)
        return 0xFFFFFFFF if sig else 0xFF808080
    raise ValueError(content)


def _channels(word):
    return [(word >> (8 * c)) & 0xFF for c in range(4)]


_INV255 = _f32(1.0 / 255)


def _unorm(byte):
    """An 8-bit channel as a float format holds it: byte * float32(1/255), in float32."""
    return _f32(byte * _INV255)


def _rgba_float(content, x, y, size, z=0):
    return [_unorm(b) for b in _channels(_texel(content, x, y, z, size))]


def _byte_of(v):
    """uint(round(v * 255.0)) of an RGBA8 texel read as float (exactly byte / 255)."""
    return int(round(v * 255.0))


def _mips(size):
    levels = 1
    while size >> levels:
        levels += 1
    return levels


def case_runinputs_named_fields():
    params = {'count': 7, 'values': [10, 20, 0, 0], 'inner': {'a': 3, 'b': 0.5}, 'scale': 2.5}
    out = [params['count']] + params['values'] + [params['inner']['a'], int(params['inner']['b'] * 4),
                                                  int(params['scale'] * 2)]
    return ints(out)


def case_runinputs_block_buffers():
    data, factor = [1, 2, 3, 4], 3
    return ints([data[t] * factor + t for t in range(4)])


def case_runinputs_stride_raw():
    items = [((1.0, 2.0), 7), ((3.0, 4.5), 8)]
    out = []
    for (x, y), ident in items:
        out += [int(x * 10), int(y * 10), ident]
    vectors = []
    for (x, y), ident in items:
        vectors += floats([x, y, float(ident), 0.5])
    return ints(out) + vectors[:6]  # the out buffer was given 6 words: only those are printed


def case_runinputs_texture_content():
    out = []
    for t in range(16):
        x, y = t % 4, t // 4
        zero = _channels(_texel('zero', x, y, 0, 4))
        one = _channels(_texel('one', x, y, 0, 4))
        chess = _channels(_texel('chessboard', x, y, 0, 4))
        grad = _channels(_texel('gradient', x * 2 + 1, y * 2, 0, 8))
        out += [zero[0] + zero[3] * 1000 + one[1] * 1000000,
                chess[0] + chess[1] * 1000 + chess[3] * 1000000,
                grad[0] + grad[1] * 256 + grad[2] * 65536,
                grad[3]]
    return out


def case_runinputs_texture_formats():
    out = [f(_rgba_float('gradient', x, 2, 4)[0]) for x in range(4)]
    out += [_mips(8), 2]  # the whole chain by default; mipMaps=2
    level1 = _rgba_float('gradient', 3, 1, 8 >> 1)
    out += [f(level1[0]), f(level1[1]), f(level1[3])]
    level2 = _rgba_float('gradient', 1, 0, 8 >> 2)
    out += [f(level2[0]), f(level2[1])]
    half = lambda x, y, size, c: f(_half(_rgba_float('chessboard', x, y, size)[c]))
    out += [half(5, 1, 8, 0), half(1, 1, 8, 0), half(3, 0, 4, 1), half(5, 1, 8, 3)]
    out.append(8)  # the width of level 0
    return out


def case_runinputs_sampled():
    grad = [_rgba_float('gradient', x, 0, 4)[0] for x in range(4)]  # r depends on x only
    scaled = lambda v: int(round(v * 510.0))
    out = [scaled(grad[1]), scaled((grad[0] + grad[1]) / 2), scaled((grad[1] + grad[2]) / 2),
           scaled((grad[3] + grad[0]) / 2)]
    cube = lambda x, y, c=0: _rgba_float('chessboard', x, y, 4)[c]
    out += [scaled(cube(1, 1)), scaled(cube(2, 1)), scaled(cube(2, 2)), scaled(cube(0, 1, 1))]
    # the centre of a face lies between texels (1..2, 1..2): the mean of the four
    out.append(scaled(sum(cube(x, y) for x in (1, 2) for y in (1, 2)) / 4))
    out.append(scaled(cube(1, 1, 3)))
    return out


def case_runinputs_storage_images():
    grad = lambda x, y: _rgba_float('gradient', x, y, 4)[0]
    out = [f(grad(x, 0)) for x in range(4)]
    out += [f(grad(3, x)) for x in range(4)]
    out += [f(_rgba_float('chessboard', x, 1, 4)[0]) for x in range(4)]
    written = {}
    for x in range(4):
        written[(x % 2, x // 2)] = x * 10 + 1
    out += [written[((x + 1) % 2, ((x + 1) % 4) // 2)] for x in range(4)]
    return out


def case_runinputs_typed_output():
    # Slang's harness text: "type: T", then %f for floats, %i for int, %u for uint, one value per line.
    lines = ['type: float'] + ['%f' % v for v in [1.5, -0.25, 1024.0, 0.0009765625]]
    lines += ['type: int32_t'] + ['%i' % v for v in [-7, 0, 2147483647]]
    lines += ['type: uint32_t'] + ['%u' % v for v in [4294967295, 42]]
    return ''.join(line + '\n' for line in lines)


def case_runinputs_harness_options():
    # The cbuffer words are the matrix's columns (-matrix-layout-column-major): M[3] = (10, 20, 30, 1).
    m = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [10, 20, 30, 1]]
    v = [1, 2, 3, 1]
    r = [sum(v[k] * m[k][c] for k in range(4)) for c in range(4)]
    words = [r[t % 4] + t * 100 for t in range(8)]  # two groups of 4 (-compute-dispatch 2,1,1)
    return ''.join('%X\n' % w for w in words)  # Slang's harness text: "%X" words


def case_runinputs_entry_specialization():
    return ints([(t + 1) * (t + 1) for t in range(4)])  # Squarer


def case_runinputs_wide_literals():
    big, negative = 0x100000002, -3
    out = [int(0.1 * 1000000000.0), int(0.1 * 10.0 + 0.5), big & 0xFFFFFFFF, big >> 32, negative & 0xFFFFFFFF, (negative >> 32) & 0xFFFFFFFF,
           int(1.5 * 4), int(-2.25 * 4), 9, int(0.1 * 100.0 + 0.5), 1, (big // 2) & 0xFFFFFFFF]
    return ints(out)


def case_runinputs_comparison_sampler():
    depth = [_rgba_float('gradient', x, 0, 4)[0] for x in range(4)]  # the red channel along x
    less = lambda reference, texel: 1 if reference < texel else 0
    return [less(0.5, d) + 10 * less(0.2, d) for d in depth]


def case_runinputs_texture_array_point():
    grad = [_rgba_float('gradient', x, 0, 4)[0] for x in range(4)]
    scaled = lambda v: int(round(v * 510.0))
    return [scaled(grad[1]), scaled(grad[1]), scaled(grad[2]), scaled((grad[1] + grad[2]) / 2), 0, scaled(grad[3])]


def case_runinputs_hierarchical():
    params = {'count': 5, 'inner': {'a': 7, 'b': 1.5}, 'values': [10, 20, 0]}
    return ints([params['count'], params['inner']['a'], int(params['inner']['b'] * 2)] + params['values'])


def case_runinputs_block_textures():
    texel3 = _rgba_float('gradient', 3, 0, 4)[0]  # u = 0.9 falls in texel 3 (point sampling)
    return [int(round(texel3 * 2.0 * 255.0)), 0, 1]  # content zero and one in R32_FLOAT: 0.0 and 1.0
