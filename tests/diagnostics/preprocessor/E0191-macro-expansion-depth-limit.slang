// Nested invocations are limited (depth 200). G drops what F expanded, so nothing is left over.
#define G(x)
#define F(x) G(x)
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
F(F(F(F(F(F(F(F(F(F(
0))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))
