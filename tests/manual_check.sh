#!/bin/sh
# tests/manual_check.sh PROGRAM... - the manual's example (examples/manual.c,
# the code at the top of aeroel.h), built as C and as C++: each prints the
# line the manual says (the Goland wing, incompressible with the 2-D slope:
# 137.6 m/s, 70.0 rad/s, torsion-dominant coalescence; the textbook's 137
# m/s). A program that was not built (no C++ compiler) is skipped.
pass=0; fail=0
want='flutter at 137.6 m/s, 70.0 rad/s (TD)'
for p in "$@"; do
    if [ ! -x "$p" ]; then echo "manual: $p not built, skipped"; continue; fi
    got=$("$p")
    if [ "$got" = "$want" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL manual: $p printed '$got', want '$want'"; fi
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
