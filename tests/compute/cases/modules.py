"""Models of the modules family (tests/compute/modules-*.slang): modules of several files, dotted and string
imports, Slang's file-name rule, re-exports and access control. Computed here, without Facet."""


def case_modules_include():
    base_offset = 10

    def palette_index(i):
        return (i * 5 + base_offset) % 8

    def wave(x):
        return x * x - base_offset
    amplitude = 3
    k_peak = 6
    return ints([amplitude * wave(2), palette_index(7), 5 * 4 + palette_index(0), amplitude * k_peak])


def case_modules_dotted():
    sibling_bias = 100
    return ints([2 * 4 + 3 * 5 + sibling_bias, 7 + 1000, 9 * 2, 5 ** 3])


def case_modules_access():
    def counter_next(step, x):
        return x + step
    fast = 4
    return ints([counter_next(3, counter_next(3, 1)), (5 * 2) * 2,
                 counter_next(fast, counter_next(fast, counter_next(fast, 0))), 2 * 100 + 1])
