/* tests/test_svg.c - the SVG writer of examples/aeroel_cli.h on degenerate
 * data (issue 8: its floating-point tick loops never ended on a data range
 * of a few ulps). Each panel must be written, well-formed enough to close,
 * with a bounded number of ticks. Last line: "N passed, N failed". */
#ifndef AEROEL_SEPARATE_IMPL   /* make links one shared build of it (build/aeroel-impl.o) */
#define AEROEL_IMPLEMENTATION
#endif
#include "../aeroel.h"
#include "../examples/aeroel_cli.h"

int main(void)
{
    static const double xs[4][3] = {{1.0, 1.0 + 2.2e-16, 1.0 + 4.4e-16}, {0.0, 0.0, 0.0},
                                    {-1e300, 0.0, 1e300}, {5e-324, 1e-323, 1.5e-323}};
    static const double ys[4][3] = {{3.0, 3.0 + 4.4e-16, 3.0}, {1e-310, 2e-310, 3e-310},
                                    {-1e308, 1e308, 0.0}, {-0.0, 0.0, 5e-324}};
    int c, passed = 0, failed = 0;
    for (c = 0; c < 4; c++) {
        char buf[1 << 16];
        FILE *f = tmpfile();
        cli_series sr;
        long n;
        size_t got;
        int ticks = 0;
        char *p;
        if (!f) { printf("FAIL: tmpfile\n"); failed++; continue; }
        memset(&sr, 0, sizeof sr);
        sr.name = "data"; sr.n = 3; sr.x = xs[c]; sr.y = ys[c]; sr.dots = 2;
        cli_svg_begin(f, 400, 300);
        cli_svg_panel(f, 0, 0, 400, 300, "degenerate", "x", "y", 1, &sr, NAN, NAN, NAN);
        cli_svg_end(f);
        n = ftell(f);
        rewind(f);
        got = fread(buf, 1, sizeof buf - 1, f);
        buf[got] = '\0';
        fclose(f);
        for (p = buf; (p = strstr(p, "stroke=\"#ddd\"")) != NULL; p++) ticks++;
        /* at most 101 grid lines an axis; the file ends with </svg> */
        if (n > 0 && ticks >= 2 && ticks <= 202 && strstr(buf, "</svg>")) passed++;
        else { failed++; printf("FAIL: case %d: %ld bytes, %d grid lines\n", c, n, ticks); }
    }
    printf("%d passed, %d failed\n", passed, failed);
    return failed != 0;
}
