#!/bin/sh
# tests/run_all.sh - every test suite of aeroel, then one closing line that
# sums them: "N passed, N failed". Exit status non-zero if any test failed.
#   TESTS=build/tests       the library test runner
#   SWEEP=build/sweep-matrix  the no-spurious sweep matrix, reduced (optional)
#   SVG=build/svg-check     the SVG writer on degenerate data (optional)
#   EIGBLK=build/eig-blocked-check  the eigensolver's blocked paths (optional)
#   THREADS=build/thread-check  concurrent analyses against serial (optional;
#                           skipped when it could not be built)
#   FUZZ=build/fuzz-replay  prefix of the fuzz targets' replay runners: every
#                           input that ever crashed or hung (optional)
#   AEROEL=build/aeroel     the command-line driver (tests/test_cli.sh)
#   PLOTS=build/plots       the SVG plots to check (optional)
TESTS=${TESTS:-build/tests}
total_p=0; total_f=0; status=0
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
suite() {   # name, command...
    name=$1; shift
    "$@" > "$T/out" 2>&1
    rc=$?
    cat "$T/out"
    line=$(tail -n 1 "$T/out")
    p=$(echo "$line" | sed -n 's/^\([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\1/p')
    f=$(echo "$line" | sed -n 's/^\([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\2/p')
    if [ -z "$p" ]; then p=0; f=1; echo "$name: no closing line (exit status $rc)"; fi
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; echo "$name: exit status $rc"; fi
    echo "== $name: $p passed, $f failed"
    total_p=$((total_p + p)); total_f=$((total_f + f))
}
suite "library" "$TESTS"
[ -n "$SWEEP" ] && suite "sweep matrix" "$SWEEP"
[ -n "$SVG" ] && suite "SVG writer" "$SVG"
[ -n "$EIGBLK" ] && suite "eigensolver, blocked paths" "$EIGBLK"
if [ -n "$THREADS" ]; then
    if [ -x "$THREADS" ]; then suite "threads" "$THREADS"; else echo "threads: not built (no pthreads), skipped"; fi
fi
if [ -n "$FUZZ" ]; then
    for t in linalg api wing analysis; do
        case $t in wing|analysis) seeds="tests/fuzz/regress/wing examples/wings" ;;
                   *) seeds="tests/fuzz/regress/$t" ;; esac
        suite "fuzz regressions ($t)" "$FUZZ-$t" $seeds
    done
fi
suite "header" sh tests/header_check.sh
suite "command-line driver" sh tests/test_cli.sh
echo "$total_p passed, $total_f failed"
[ "$total_f" -eq 0 ]
