/* tests/aeroel_impl.c - aeroel's implementation, compiled once (build/aeroel-impl.o)
 * and linked into the test programs, which make builds with
 * -DAEROEL_SEPARATE_IMPL. Each of them still defines AEROEL_IMPLEMENTATION
 * itself when compiled on its own (make sanitize, make fuzz, make lint). */
#define AEROEL_IMPLEMENTATION
#include "../aeroel.h"

/* the eigensolver's internals for tests/test_eig_blocked.c (tests/eig_internals.h) */
#include "eig_internals.h"
int aeroel_test_aed(int n, double *h, int ldh, int ktop, int kbot, int nw, int wantt, double *z, int ldz,
                    int zlo, int zhi, double *wr, double *wi, double *sr, double *si, int *pns, int *pnd,
                    double *ws)
{
    return aeroel__aed(n, h, ldh, ktop, kbot, nw, wantt, z, ldz, zlo, zhi, wr, wi, sr, si, pns, pnd, ws);
}
void aeroel_test_balance(int n, double *a, int lda, int *plo, int *phi, double *scale, int *perm, int scaling)
{
    aeroel__balance(n, a, lda, plo, phi, scale, perm, scaling);
}
int aeroel_test_eig_al2(int n, const double *a, int lda, double *wr, double *wi, double *v, int ldv, int check,
                        int *stats)
{
    return aeroel__eig_al2(NULL, n, a, lda, wr, wi, v, ldv, check, stats);
}
int aeroel_test_gemm_avx2(void) { return aeroel__gemm_avx2(); }
void aeroel_test_gemm_k(int kern, int m, int n, int k, double alpha, const double *a, int ars, int acs,
                        const double *b, int brs, int bcs, double *c, int ldc, double *pack)
{
    aeroel__gemm_k(kern, m, n, k, alpha, a, ars, acs, b, brs, bcs, c, ldc, pack);
}
void aeroel_test_eig_resid_all(int n, const double *a, const double *wr, const double *wi, const double *v,
                               int ldv, double *r, double *res, double *ws)
{
    aeroel__eig_resid_all(n, a, wr, wi, v, ldv, r, res, ws);
}
double aeroel_test_eig_residual(int n, const double *a, const double *wr, const double *wi, const double *v,
                                int ldv, int j)
{
    return aeroel__eig_residual(n, a, wr, wi, v, ldv, j);
}
void aeroel_test_form_q(int n, double *a, int lda, int lo, int hi, const double *tau, double *q, int ldq,
                        double *work, int blocked)
{
    aeroel__form_q(n, a, lda, lo, hi, tau, q, ldq, work, blocked);
}
size_t aeroel_test_hess_ws(int n) { return aeroel__hess_ws(n); }
void aeroel_test_hessenberg(int n, double *a, int lda, int lo, int hi, int full, double *tau, double *work)
{
    aeroel__hessenberg(n, a, lda, lo, hi, full, tau, work);
}
void aeroel_test_hessenberg_unblocked(int n, double *a, int lda, int lo, int hi, int kstart, int full,
                                      double *tau, double *work)
{
    aeroel__hessenberg_unblocked(n, a, lda, lo, hi, kstart, full, tau, work);
}
int aeroel_test_hqr(const aeroel_allocator *al, int n, double *h, int ldh, int lo, int hi, int wantt,
                    double *z, int ldz, double *wr, double *wi)
{
    return aeroel__hqr(al, n, h, ldh, lo, hi, wantt, z, ldz, wr, wi);
}
int aeroel_test_hqr2(int n, double *h, int ldh, int lo, int hi, int wantt, double *z, int ldz, int zlo,
                     int zhi, double *wr, double *wi)
{
    return aeroel__hqr2(n, h, ldh, lo, hi, wantt, z, ldz, zlo, zhi, wr, wi);
}
int aeroel_test_hqr_ms(const aeroel_allocator *al, int n, double *h, int ldh, int lo, int hi, int wantt,
                       double *z, int ldz, int zlo, int zhi, double *wr, double *wi, int itcap, int nmin)
{
    return aeroel__hqr_ms(al, n, h, ldh, lo, hi, wantt, z, ldz, zlo, zhi, wr, wi, itcap, nmin);
}
void aeroel_test_schur_vectors(int n, double *t, int ldt, const double *wr, const double *wi, double *q,
                               int ldq, double *work, int blocked)
{
    aeroel__schur_vectors(n, t, ldt, wr, wi, q, ldq, work, blocked);
}
int aeroel_test_swap_blocks(int nt, double *t, int ldt, double *w, int ldw, int nw, int j, int n1, int n2)
{
    return aeroel__swap_blocks(nt, t, ldt, w, ldw, nw, j, n1, n2);
}
void aeroel_test_transpose(int n, double *a, int lda) { aeroel__transpose(n, a, lda); }
size_t aeroel_test_gemm_ws(void) { return AEROEL__GEMM_WS; }
void aeroel_test_gemv(int kern, int nr, int m, const double *a, int lda, const double *x, double *y, int incy,
                      double *acc)
{
    aeroel__gemv(kern, nr, m, a, lda, x, y, incy, acc);
}
void aeroel_test_refl3_rows_k(int kern, double *r0, double *r1, double *r2, int j0, int j1, double v2, double v3,
                              double t1, double t2, double t3)
{
    aeroel__refl3_rows_k(kern, r0, r1, r2, j0, j1, v2, v3, t1, t2, t3);
}
void aeroel_test_refl_seq_left(int kern, int nq, const double *rf, double *a, int lda, int roff, int c0, int c1)
{
    aeroel__refl_seq_left(kern, nq, rf, a, lda, roff, c0, c1);
}
int aeroel_test_rf(void) { return AEROEL__RF; }
double aeroel_test_house(int m, double *alpha, double *x, int inc) { return aeroel__house(m, alpha, x, inc); }
void aeroel_test_hessenberg_unblocked_k(int kern, int n, double *a, int lda, int lo, int hi, int kstart, int full,
                                        double *tau, double *work)
{
    aeroel__hessenberg_unblocked_k(kern, n, a, lda, lo, hi, kstart, full, tau, work);
}
