// #line needs a decimal line number.
#line ten
