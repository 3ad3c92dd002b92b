"""Models of the lead's compute programs (tests/compute/byte-address-typed.slang, array-get-count.slang):
computed here, without Facet."""


def case_byte_address_typed():
    words = [7, f(1.5), f(2.5), 11, 12, f(4.0), f(5.0), f(6.0)]
    record = [7 + 100, f(1.5), f(2.5), 11, 11 + 12, f(4.0), f(5.0), f(6.0)]
    tail = [f(1.5 * 0.5), i(-1), 6, 12, 11, (7 + 100) * 2, 2]
    return ints(words + record + tail + [0])


def case_array_get_count():
    # kTable.getCount() + kTable[2]; a.getCount(); sumAll(a) = (1+2+3)*10 + 3; m.getCount()*10 + m[0].getCount();
    # the count of a generic struct's array field.
    return ints([4 + 3, 3, 63, 25, 6])
