/* tests/test_eig_blocked.c - the blocked paths of the eigensolver (above
 * AEROEL__HESS_NX columns): blocked Hessenberg reduction, blocked Q
 * formation and the back-transform V = Q X by matrix products, each
 * against its unblocked counterpart (static functions of aeroel.h, hence a
 * program of its own), and the drivers on matrices of known spectrum at
 * sizes above the crossover. Last line: "N passed, N failed".
 *
 * Tolerances: every path is backward stable, so similarity residuals and
 * orthogonality are ~ c n eps (eps = 2.2e-16; n <= 320 gives n eps =
 * 7.1e-14); 1e-12 allows c ~ 14. Two reductions of the same matrix that
 * differ only in rounding give eigenvalues within kappa c n eps ||A||, with
 * eigenvalue condition numbers kappa below ~1e3 for these matrices: 1e-10
 * ||A||. */
#define AEROEL_IMPLEMENTATION
#include "test.h"
#include <stdlib.h>
#include <string.h>

int test_passed = 0, test_failed = 0;

#define BN 320
#define BPI 3.14159265358979323846

static unsigned long long bseed = 1;
static double brnd(void)
{
    bseed = bseed * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(bseed >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

static double fro(int n, const double *a)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n * n; i++) s += a[i] * a[i];
    return sqrt(s);
}

/* ||Q^T A Q - H||_F / ||A||_F and ||Q^T Q - I||_F (H: entries on and above
 * the subdiagonal of h) */
static void sim_check(int n, const double *a, const double *h, const double *q,
                      double *res, double *orth)
{
    static double aq[BN * BN];
    double r = 0.0, o = 0.0;
    int i, j, k;
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            double s = 0.0;
            for (k = 0; k < n; k++) s += a[i * n + k] * q[k * n + j];
            aq[i * n + j] = s;
        }
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            double s = 0.0, t = 0.0, hij = j >= i - 1 ? h[i * n + j] : 0.0;
            for (k = 0; k < n; k++) { s += q[k * n + i] * aq[k * n + j]; t += q[k * n + i] * q[k * n + j]; }
            r += (s - hij) * (s - hij);
            t -= i == j ? 1.0 : 0.0;
            o += t * t;
        }
    *res = sqrt(r) / fro(n, a);
    *orth = sqrt(o);
}

/* largest distance from an eigenvalue of (wr, wi) to the nearest of
 * (tr, ti), over scale */
static double match(int n, const double *wr, const double *wi, const double *tr,
                    const double *ti, double scale)
{
    double worst = 0.0;
    int i, j;
    for (i = 0; i < n; i++) {
        double best = 1e300;
        for (j = 0; j < n; j++) {
            double d = hypot(wr[i] - tr[j], wi[i] - ti[j]);
            if (d < best) best = d;
        }
        if (best > worst) worst = best;
    }
    return worst / scale;
}

/* ||A v - lambda v|| / (||A||_F ||v||), worst pair */
static double vec_res(int n, const double *a, const double *wr, const double *wi, const double *v)
{
    double an = fro(n, a), worst = 0.0;
    int i, j, k;
    for (j = 0; j < n; j++) {
        int c = wi[j] != 0.0 && j + 1 < n;
        double r = 0.0, nr = 0.0;
        for (i = 0; i < n; i++) {
            double sr = 0.0, si = 0.0, xr = v[i * n + j], xi = c ? v[i * n + j + 1] : 0.0;
            for (k = 0; k < n; k++) {
                sr += a[i * n + k] * v[k * n + j];
                if (c) si += a[i * n + k] * v[k * n + j + 1];
            }
            sr -= wr[j] * xr - wi[j] * xi;
            si -= wr[j] * xi + wi[j] * xr;
            r += sr * sr + si * si;
            nr += xr * xr + xi * xi;
        }
        r = sqrt(r / nr) / an;
        if (r > worst) worst = r;
        if (c) j++;
    }
    return worst;
}

/* [0 I 0; -K -C -E; 0 F -P] as in tests/bench/bench_eig.c, n = 2 nm + nl */
static void make_aero(int nm, int nl, double *a)
{
    static double b[BN * BN];
    int n = 2 * nm + nl, i, j, k;
    memset(a, 0, sizeof(double) * n * n);
    for (i = 0; i < nm * nm; i++) b[i] = brnd();
    for (i = 0; i < nm; i++) {
        a[i * n + nm + i] = 1.0;
        for (j = 0; j < nm; j++) {
            double kij = 0.0, om = 1.0 + 9.0 * i / (nm - 1);
            for (k = 0; k < nm; k++) kij += b[i * nm + k] * b[j * nm + k];
            kij /= nm;
            if (i == j) kij += om * om;
            a[(nm + i) * n + j] = -kij;
            a[(nm + i) * n + nm + j] = -(0.01 * (b[i * nm + j] + b[j * nm + i]) + (i == j ? 0.05 : 0.0));
        }
        for (j = 0; j < nl; j++) a[(nm + i) * n + 2 * nm + j] = -0.5 * brnd();
    }
    for (i = 0; i < nl; i++) {
        for (j = 0; j < nm; j++) a[(2 * nm + i) * n + nm + j] = brnd();
        a[(2 * nm + i) * n + 2 * nm + i] = -(0.1 + 1.9 * i / (nl > 1 ? nl - 1 : 1));
    }
}

/* the Hessenberg reduction, Q and the Schur vectors, blocked against
 * unblocked, on a (n x n, lo = 0, hi = n - 1: no balancing) */
static void blocked_vs_unblocked(const char *name, int n, const double *a, int entrywise)
{
    static double hb[BN * BN], hu[BN * BN], qb[BN * BN], qu[BN * BN], t[BN * BN], t2[BN * BN];
    static double ws[2 * BN + 66 * BN + AEROEL__GEMM_WS + 3 * 16 * BN + 16 * 16 + BN];
    double taub[BN], tauu[BN], wr[BN], wi[BN], wr2[BN], wi2[BN];
    double an = fro(n, a), res, orth, d;
    int i;
    memcpy(hb, a, sizeof(double) * n * n);
    memcpy(hu, a, sizeof(double) * n * n);
    aeroel__hessenberg(n, hb, n, 0, n - 1, 1, taub, ws);
    aeroel__hessenberg_unblocked(n, hu, n, 0, n - 1, 0, 1, tauu, ws);
    /* the same reflectors up to rounding: for a dense random matrix H is
     * far from reduced and the implicit-Q theorem makes it agree entry by
     * entry (to rounding amplified by the inverse subdiagonals; measured
     * 2e-13 at n = 209); for structured matrices (zero blocks, grading)
     * small subdiagonals amplify rounding more (6e-12 on the aero matrix),
     * so there only residuals, orthogonality and eigenvalues count */
    for (i = 0, d = 0.0; i < n * n; i++) if (i / n <= i % n + 1) d += (hb[i] - hu[i]) * (hb[i] - hu[i]);
    d = sqrt(d) / an;
    if (entrywise) CHECK(d <= 1e-12, "%s n = %d: blocked and unblocked H differ by %.3g ||A||", name, n, d);
    aeroel__form_q(n, hb, n, 0, n - 1, taub, qb, n, ws, 1);
    aeroel__form_q(n, hu, n, 0, n - 1, tauu, qu, n, ws, 0);
    sim_check(n, a, hb, qb, &res, &orth);
    CHECK(res <= 1e-12 && orth <= 1e-12, "%s n = %d: blocked Q^T A Q - H %.3g, Q^T Q - I %.3g", name, n, res, orth);
    printf("   %s n = %d: H blocked vs unblocked %.2e ||A||; blocked Q^T A Q - H %.2e ||A||, Q^T Q - I %.2e",
           name, n, d, res, orth);
    sim_check(n, a, hu, qu, &res, &orth);
    CHECK(res <= 1e-12 && orth <= 1e-12, "%s n = %d: unblocked Q^T A Q - H %.3g, Q^T Q - I %.3g", name, n, res, orth);
    /* the Schur form of the blocked H, then its vectors both ways */
    aeroel__transpose(n, qb, n);   /* aeroel__hqr accumulates into Q^T */
    aeroel__transpose(n, qu, n);
    CHECK_STATUS(aeroel__hqr(n, hb, n, 0, n - 1, 1, qb, n, wr, wi), AEROEL_OK);
    CHECK_STATUS(aeroel__hqr(n, hu, n, 0, n - 1, 1, qu, n, wr2, wi2), AEROEL_OK);
    aeroel__transpose(n, qb, n);
    aeroel__transpose(n, qu, n);
    d = match(n, wr, wi, wr2, wi2, an);
    CHECK(d <= 1e-10, "%s n = %d: eigenvalues of blocked and unblocked H differ by %.3g ||A||", name, n, d);
    memcpy(t, hb, sizeof(double) * n * n);
    memcpy(t2, hb, sizeof(double) * n * n);
    memcpy(qu, qb, sizeof(double) * n * n);
    aeroel__schur_vectors(n, t, n, wr, wi, qb, n, ws, 1);
    aeroel__schur_vectors(n, t2, n, wr, wi, qu, n, ws, 0);
    /* same x, V = Q X summed in another order: ~ n eps per entry (x has
     * max modulus 1, Q orthogonal) */
    for (i = 0, d = 0.0; i < n * n; i++) if (fabs(qb[i] - qu[i]) > d) d = fabs(qb[i] - qu[i]);
    CHECK(d <= 1e-12, "%s n = %d: V = Q X blocked vs unblocked differ by %.3g", name, n, d);
    printf("; V blocked vs unblocked %.2e\n", d);
}

/* orthogonal similarity of a quasi-triangular d by reflectors I - 2 u u^T
 * (three of them, random u): a = P d P^T, eigenvalues those of d */
static void similar(int n, const double *d, double *a)
{
    static double u[BN], w[BN];
    int r, i, j;
    memcpy(a, d, sizeof(double) * n * n);
    for (r = 0; r < 3; r++) {
        double nu = 0.0;
        for (i = 0; i < n; i++) { u[i] = brnd(); nu += u[i] * u[i]; }
        nu = sqrt(nu);
        for (i = 0; i < n; i++) u[i] /= nu;
        /* a <- (I - 2uu^T) a (I - 2uu^T) */
        for (j = 0; j < n; j++) {
            double s = 0.0;
            for (i = 0; i < n; i++) s += u[i] * a[i * n + j];
            w[j] = s;
        }
        for (i = 0; i < n; i++)
            for (j = 0; j < n; j++) a[i * n + j] -= 2.0 * u[i] * w[j];
        for (i = 0; i < n; i++) {
            double s = 0.0;
            for (j = 0; j < n; j++) s += a[i * n + j] * u[j];
            w[i] = s;
        }
        for (i = 0; i < n; i++)
            for (j = 0; j < n; j++) a[i * n + j] -= 2.0 * w[i] * u[j];
    }
}

/* the drivers on a with known eigenvalues (tr, ti): eigenvalues of both
 * drivers within tol ||A||_F, eig and eigvals the same (same arithmetic on
 * the active block: 1e-13 ||A|| as in tests/test_eig.c), eigenpair
 * residuals <= 1e-12 */
static void known(const char *name, int n, const double *a, const double *tr, const double *ti, double tol)
{
    static double h[BN * BN], v[BN * BN];
    double wr[BN], wi[BN], wr2[BN], wi2[BN], an = fro(n, a), d, r;
    CHECK_STATUS(aeroel_eig(n, a, n, wr, wi, v, n), AEROEL_OK);
    memcpy(h, a, sizeof(double) * n * n);
    CHECK_STATUS(aeroel_eigvals(n, h, n, wr2, wi2), AEROEL_OK);
    d = match(n, wr2, wi2, wr, wi, an);
    CHECK(d <= 1e-13, "%s n = %d: aeroel_eigvals and aeroel_eig differ by %.3g ||A||", name, n, d);
    r = vec_res(n, a, wr, wi, v);
    CHECK(r <= 1e-12, "%s n = %d: eigenpair residual %.3g", name, n, r);
    if (tr) {
        d = match(n, wr, wi, tr, ti, an);
        CHECK(d <= tol, "%s n = %d: eigenvalues off the known ones by %.3g ||A|| (> %.1g)", name, n, d, tol);
        CHECK(match(n, tr, ti, wr, wi, an) <= tol, "%s n = %d: a known eigenvalue missed", name, n);
        printf("   %s n = %d: known spectrum %.2e ||A||, residual %.2e\n", name, n, d, r);
    } else {
        printf("   %s n = %d: residual %.2e\n", name, n, r);
    }
}

int main(void)
{
    static double a[BN * BN], d[BN * BN];
    double tr[BN], ti[BN];
    int n, i, j;

    TEST_GROUP("eig, blocked paths: Hessenberg, Q and V = Q X against the unblocked ones");
    bseed = 42;
    for (n = 98; n <= 320; n += 111) {   /* 98 (just above the crossover), 209, 320 */
        for (i = 0; i < n * n; i++) a[i] = brnd();
        blocked_vs_unblocked("random", n, a, 1);
    }
    make_aero(60, 40, a);
    blocked_vs_unblocked("aero", 160, a, 0);
    make_aero(110, 80, a);
    for (i = 0; i < 300; i++)   /* graded rows and columns (no balancing here) */
        for (j = 0; j < 300; j++) a[i * 300 + j] *= pow(2.0, 0.02 * (j - i));
    blocked_vs_unblocked("graded aero", 300, a, 0);

    TEST_GROUP("eig, above the crossover: prescribed spectra, companion, aero");
    /* quasi-triangular d: real eigenvalues spread over [-3, 3] and pairs
     * x +- i y, y in [0.5, 1.5]; strictly upper part random, of norm
     * ~0.2, so d is close to normal and every eigenvalue has a condition
     * number of order 1; similar() hides the structure. Errors ~ n eps
     * ||A||; the bound 1e-10 ||A|| allows kappa up to ~1e3 */
    for (n = 130; n <= 290; n += 160) {
        memset(d, 0, sizeof(double) * n * n);
        for (i = 0; i < n; i++)
            for (j = i + 1; j < n; j++) d[i * n + j] = 0.3 * brnd() / sqrt((double)n);
        for (i = 0; i < n;) {
            if (i % 3 == 2 && i + 1 < n) {   /* a pair [x y; -y x] */
                double x = -2.0 + 4.0 * i / n, y = 0.5 + (double)i / n;
                d[i * n + i] = x; d[i * n + i + 1] = y; d[(i + 1) * n + i] = -y; d[(i + 1) * n + i + 1] = x;
                tr[i] = x; ti[i] = y; tr[i + 1] = x; ti[i + 1] = -y;
                i += 2;
            } else {
                d[i * n + i] = tr[i] = -3.0 + 6.0 * i / n;
                ti[i] = 0.0;
                i++;
            }
        }
        similar(n, d, a);
        known("prescribed", n, a, tr, ti, 1e-10);
    }
    /* companion of x^n - 1: roots of unity, each of condition ~ 1 */
    n = 200;
    memset(a, 0, sizeof(double) * n * n);
    a[n - 1] = 1.0;
    for (i = 1; i < n; i++) a[i * n + i - 1] = 1.0;
    for (i = 0; i < n; i++) { tr[i] = cos(2.0 * BPI * i / n); ti[i] = sin(2.0 * BPI * i / n); }
    /* ||A||_F = sqrt(n); eigenvalue errors ~ n eps: 1e-12 ||A|| */
    known("companion x^n - 1", n, a, tr, ti, 1e-12);
    /* the bench's aero matrices at n = 200 and 300 (residuals only) */
    bseed = 977;
    make_aero(70, 60, a);
    known("aero", 200, a, NULL, NULL, 0.0);
    make_aero(110, 80, a);
    known("aero", 300, a, NULL, NULL, 0.0);

    printf("%d passed, %d failed\n", test_passed, test_failed);
    return test_failed != 0;
}
