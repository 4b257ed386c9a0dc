/* bench/bench_aero.c - cost of the aeroelastic analysis of the Table 5 wing
 * (theta = -70 deg, a = -0.45, sea level): state size, one state-matrix
 * assembly, one eigenvalue solve, one whole boundary search from a cold
 * start, and the number of eigenvalue solves the search needed; the same
 * boundary by the p-k method with the exact loads (aeroel_flutter_pk); and
 * the cost of one exact oscillating-airfoil solution (aeroel_possio) per
 * (M, k). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime under -std=c99 */
#define AEROEL_IMPLEMENTATION
#include "../../aeroel.h"
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <math.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int run(int model, int n)
{
    aeroel_material mat = {206.8e9, 5.17e9, 3.1e9, 3.1e9, 2.55e9, 0.25, 1528.0};
    double theta = -70.0, *A, *wr, *wi, t0, ta, te, ts;
    aeroel_box box;
    aeroel_section sec;
    aeroel_structure st;
    aeroel_aeroelastic ae;
    aeroel_wing w = {0};
    aeroel_flow f;
    aeroel_instability r;
    int k, reps, s;
    w.semichord = 0.8; w.a = -0.45; w.model = model;
    if ((s = aeroel_box_layup(&box, 0.757, 0.1, 0.03, AEROEL_CAS, &mat, 1, &theta)) ||
        (s = aeroel_box_section(&box, NULL, &sec)) ||
        (s = aeroel_structure_init(&st, &sec, 14.0, n)))
        return s;
    if ((s = aeroel_aeroelastic_init(&ae, &st, &w)) != AEROEL_OK) {
        aeroel_structure_free(&st);
        return s;
    }
    A = (double *)malloc(sizeof(double) * ae.nstate * ae.nstate);
    wr = (double *)malloc(sizeof(double) * 2 * ae.nstate);
    wi = wr + ae.nstate;
    f.density = 1.225; f.speed_of_sound = 340.0; f.mach = 0.5;
    reps = 0; t0 = now();
    do { aeroel_state_matrix(&ae, &f, A, ae.nstate); reps++; } while (now() - t0 < 0.3);
    ta = (now() - t0) / reps;
    reps = 0; te = 0.0;
    do {
        aeroel_state_matrix(&ae, &f, A, ae.nstate);
        t0 = now();
        aeroel_eigvals(ae.nstate, A, ae.nstate, wr, wi);
        te += now() - t0;
        reps++;
    } while (te < 0.3);
    te /= reps;
    {
        aeroel_search o = {0};
        double tc;
        o.skip_coalescence = 1;
        t0 = now();
        k = aeroel_stability(&ae, 1.225, 340.0, &o, &r);
        ts = now() - t0;
        t0 = now();
        aeroel_stability(&ae, 1.225, 340.0, NULL, &r);
        tc = now() - t0;
        printf("%-15s n = %2d  state %4d  assembly %7.3f ms  eigvals %7.3f ms  search %7.1f ms "
               "(%d solves, M = %.4f, status %d); with coalescence tracking %7.1f ms (+%d, %s)\n",
               model == AEROEL_AERO_COMPRESSIBLE ? "compressible" : "incompressible", n, ae.nstate,
               1e3 * ta, 1e3 * te, 1e3 * ts, r.nsolves, r.mach, k, 1e3 * tc, r.nclassify, r.code);
        t0 = now();
        k = aeroel_flutter_pk(&ae, 1.225, 340.0, NULL, &r);
        tc = now() - t0;
        printf("%-15s n = %2d  p-k with exact loads: %7.1f ms (%d load solutions, M = %.4f, status %d); "
               "%.2f of the state-space search\n", "", n, 1e3 * tc, r.nsolves, r.mach, k, tc / ts);
    }
    free(A);
    free(wr);
    aeroel_aeroelastic_free(&ae);
    aeroel_structure_free(&st);
    return AEROEL_OK;
}

/* one exact solution per (M, k) */
static void bench_possio(void)
{
    static const double Ms[4] = {0.3, 0.5, 0.7, 0.85}, ks[4] = {0.1, 0.5, 1.0, 2.0};
    int i, j;
    printf("aeroel_possio (exact oscillating airfoil), ms per solution (pressure modes):\n   k:");
    for (j = 0; j < 4; j++) printf("  %11.1f", ks[j]);
    printf("\n");
    for (i = 0; i < 4; i++) {
        printf("   M = %.2f", Ms[i]);
        for (j = 0; j < 4; j++) {
            double q[8], t0 = now(), t;
            int reps = 0;
            do { aeroel_possio(Ms[i], ks[j], -0.4, 0, q); reps++; } while (now() - t0 < 0.2);
            t = (now() - t0) / reps;
            printf("  %6.2f (%3d)", 1e3 * t, 12 + (int)ceil(1.2 * ks[j] / (1.0 - Ms[i])));
        }
        printf("\n");
    }
}

int main(void)
{
    static const int ns[3] = {8, 12, 16};
    int i, m, s;
    bench_possio();
    printf("Table 5 wing, theta = -70 deg, a = -0.45, sea level (Fig. 13 case)\n");
    for (m = 0; m < 2; m++)
        for (i = 0; i < 3; i++)
            if ((s = run(m == 0 ? AEROEL_AERO_COMPRESSIBLE : AEROEL_AERO_INCOMPRESSIBLE, ns[i])) != AEROEL_OK)
                printf("model %d n = %d: %s\n", m, ns[i], aeroel_strerror(s));
    return 0;
}
