# aeroel - build, run, test and benchmark. Needs only a C compiler and make.
CC      ?= cc
CFLAGS  ?= -std=c99 -O2 -Wall -Wextra -pedantic
LDLIBS  = -lm
B       = build
TESTS   = tests/run.c tests/test_structure.c tests/test_exact.c tests/test_eig.c tests/test_possio.c tests/test_indicial.c tests/test_aero.c tests/test_paper.c tests/test_response.c tests/test_alloc.c tests/test_rational.c
EXAMPLES = $(B)/structure $(B)/embed $(B)/parallel-serial $(B)/response $(B)/aeroel $(B)/tn2121 $(B)/aeroel-plots
CLI_DEPS = aeroel.h examples/aeroel_cli.h
FIGS    = fig3 fig5 fig6 fig13 fig14 fig15 loads

.PHONY: all run test test-lib test-cli plots sanitize valgrind bench clean indicial-table sweep-check fuzz lint tsan parallel
all: $(EXAMPLES) $(B)/tests $(B)/sweep-matrix $(B)/svg-check

$(B):
	@mkdir -p $(B)

$(B)/structure: examples/structure.c aeroel.h | $(B)
	$(CC) $(CFLAGS) -I. examples/structure.c -o $@ $(LDLIBS)

$(B)/parallel-serial: examples/parallel.c aeroel.h | $(B)
	$(CC) $(CFLAGS) -I. examples/parallel.c -o $@ $(LDLIBS)

$(B)/embed: examples/embed.c aeroel.h | $(B)
	$(CC) $(CFLAGS) -I. examples/embed.c -o $@ $(LDLIBS)

$(B)/response: examples/response.c aeroel.h | $(B)
	$(CC) $(CFLAGS) -I. examples/response.c -o $@ $(LDLIBS)

$(B)/aeroel: examples/aeroel.c $(CLI_DEPS) | $(B)
	$(CC) $(CFLAGS) -I. examples/aeroel.c -o $@ $(LDLIBS)

$(B)/tn2121: examples/tn2121.c $(CLI_DEPS) | $(B)
	$(CC) $(CFLAGS) -I. examples/tn2121.c -o $@ $(LDLIBS)

$(B)/aeroel-plots: examples/plots.c $(CLI_DEPS) | $(B)
	$(CC) $(CFLAGS) -I. examples/plots.c -o $@ $(LDLIBS)

$(B)/tests: $(TESTS) tests/test.h tests/theodorsen.h tests/indicial_fit.h aeroel.h examples/aeroel_cli.h | $(B)
	$(CC) $(CFLAGS) -I. $(TESTS) -o $@ $(LDLIBS)

# the fuzz targets replaying their regression inputs (and the wing files)
FUZZ_TARGETS = linalg api wing analysis
$(B)/fuzz-replay-%: tests/fuzz/fuzz_%.c tests/fuzz/standalone.c tests/fuzz/fuzz.h $(CLI_DEPS) | $(B)
	$(CC) $(CFLAGS) tests/fuzz/fuzz_$*.c tests/fuzz/standalone.c -o $@ $(LDLIBS)

# the thread test needs POSIX threads; without them make test goes on without it
$(B)/thread-check: tests/test_threads.c aeroel.h | $(B)
	-$(CC) $(CFLAGS) -pthread tests/test_threads.c -o $@ $(LDLIBS)

$(B)/svg-check: tests/test_svg.c $(CLI_DEPS) | $(B)
	$(CC) $(CFLAGS) tests/test_svg.c -o $@ $(LDLIBS)

$(B)/sweep-matrix: tests/sweep_matrix.c aeroel.h | $(B)
	$(CC) $(CFLAGS) tests/sweep_matrix.c -o $@ $(LDLIBS)

# The main job: the NACA TN-2121 validation table, after the structural
# validation (Table 2, Table 5 versus ply angle).
run: $(B)/structure $(B)/tn2121
	./$(B)/structure
	./$(B)/tn2121

# Every test: the library's, then the command-line driver's (whose last line
# sums both).
test: $(B)/tests $(B)/aeroel $(B)/sweep-matrix $(B)/svg-check $(B)/thread-check $(FUZZ_TARGETS:%=$(B)/fuzz-replay-%) plots
	TESTS=$(B)/tests SWEEP=$(B)/sweep-matrix SVG=$(B)/svg-check FUZZ=$(B)/fuzz-replay AEROEL=$(B)/aeroel \
	    THREADS=$(B)/thread-check PLOTS=$(B)/plots sh tests/run_all.sh

# the parallel parametric study (OpenMP where the compiler has it)
parallel: | $(B)
	$(CC) $(CFLAGS) -fopenmp -I. examples/parallel.c -o $(B)/parallel $(LDLIBS) 2>/dev/null || \
	    $(CC) $(CFLAGS) -I. examples/parallel.c -o $(B)/parallel $(LDLIBS)
	./$(B)/parallel

# the thread test under ThreadSanitizer
tsan: | $(B)
	$(CC) -std=c99 -O1 -g -fsanitize=thread -pthread tests/test_threads.c -o $(B)/thread-check-tsan $(LDLIBS)
	./$(B)/thread-check-tsan

# cppcheck and clang-tidy, no finding allowed
lint:
	sh tests/lint.sh

# libFuzzer runs of FUZZ_TIME seconds per target (clang); new findings land
# in build/fuzz/; copy each into tests/fuzz/regress/TARGET/ with its fix.
FUZZ_TIME ?= 60
fuzz: | $(B)
	sh tests/fuzz/run.sh $(B) $(FUZZ_TIME) $(FUZZ_TARGETS)

# The whole sweep matrix of issue 10 (8 wings, -45..45 deg, both models,
# n = 6..24; a few minutes): run by CI after make test.
sweep-check: $(B)/sweep-matrix
	./$(B)/sweep-matrix --full

test-lib: $(B)/tests
	./$(B)/tests

test-cli: $(B)/aeroel plots
	PLOTS=$(B)/plots AEROEL=$(B)/aeroel sh tests/test_cli.sh

# One SVG (and its CSV) per paper figure the model covers.
plots: $(FIGS:%=$(B)/plots/%.svg)

$(B)/plots/%.svg: $(B)/aeroel-plots
	@mkdir -p $(B)/plots
	./$(B)/aeroel-plots $* $(B)/plots

# The tests under AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize: | $(B)
	$(CC) -std=c99 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined \
	    -fno-sanitize-recover=all -I. $(TESTS) -o $(B)/tests-san $(LDLIBS)
	$(CC) -std=c99 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined \
	    -fno-sanitize-recover=all -I. examples/aeroel.c -o $(B)/aeroel-san $(LDLIBS)
	$(CC) -std=c99 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined \
	    -fno-sanitize-recover=all tests/sweep_matrix.c -o $(B)/sweep-matrix-san $(LDLIBS)
	for t in $(FUZZ_TARGETS); do \
	    $(CC) -std=c99 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all \
	        tests/fuzz/fuzz_$$t.c tests/fuzz/standalone.c -o $(B)/fuzz-san-$$t $(LDLIBS) || exit 1; done
	TESTS=$(B)/tests-san SWEEP=$(B)/sweep-matrix-san FUZZ=$(B)/fuzz-san AEROEL=$(B)/aeroel-san \
	    sh tests/run_all.sh

valgrind: $(B)/tests
	valgrind --error-exitcode=1 --leak-check=full -q ./$(B)/tests

# The compressible indicial table of aeroel.h, fitted to the exact solution
# (a few minutes): prints the rows to paste between the table markers of
# aeroel.h, the accuracy per Mach number on the terminal.
indicial-table: | $(B)
	$(CC) $(CFLAGS) -I. tests/gen_indicial.c -o $(B)/gen_indicial $(LDLIBS)
	./$(B)/gen_indicial 3 3 > $(B)/indicial_table.txt
	@echo "rows in $(B)/indicial_table.txt"

bench: | $(B)
	sh tests/bench/run.sh $(B)

clean:
	rm -rf $(B)
