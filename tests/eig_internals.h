/* tests/eig_internals.h - the eigensolver's internal (static) functions of
 * aeroel.h that tests/test_eig_blocked.c calls, as wrappers with external
 * names that tests/aeroel_impl.c defines: make links the test to the shared
 * build of the implementation (build/aeroel-impl.o) instead of compiling a
 * whole copy of the library for it. Compiled on its own (make sanitize,
 * make lint) the test includes the implementation and calls the statics. */
#ifndef AEROEL_EIG_INTERNALS_H
#define AEROEL_EIG_INTERNALS_H
#include <stddef.h>
#include "../aeroel.h"
#ifdef __cplusplus
extern "C" {
#endif
int aeroel_test_aed(int n, double *h, int ldh, int ktop, int kbot, int nw, int wantt, double *z, int ldz,
                    int zlo, int zhi, double *wr, double *wi, double *sr, double *si, int *pns, int *pnd,
                    double *ws);
void aeroel_test_balance(int n, double *a, int lda, int *plo, int *phi, double *scale, int *perm, int scaling);
int aeroel_test_eig_al2(int n, const double *a, int lda, double *wr, double *wi, double *v, int ldv, int check,
                        int *stats);
int aeroel_test_gemm_avx2(void);
void aeroel_test_gemm_k(int kern, int m, int n, int k, double alpha, const double *a, int ars, int acs,
                        const double *b, int brs, int bcs, double *c, int ldc, double *pack);
void aeroel_test_eig_resid_all(int n, const double *a, const double *wr, const double *wi, const double *v,
                               int ldv, double *r, double *res, double *ws);
double aeroel_test_eig_residual(int n, const double *a, const double *wr, const double *wi, const double *v,
                                int ldv, int j);
void aeroel_test_form_q(int n, double *a, int lda, int lo, int hi, const double *tau, double *q, int ldq,
                        double *work, int blocked);
size_t aeroel_test_hess_ws(int n);
void aeroel_test_hessenberg(int n, double *a, int lda, int lo, int hi, int full, double *tau, double *work);
void aeroel_test_hessenberg_unblocked(int n, double *a, int lda, int lo, int hi, int kstart, int full,
                                      double *tau, double *work);
int aeroel_test_hqr(const aeroel_allocator *al, int n, double *h, int ldh, int lo, int hi, int wantt,
                    double *z, int ldz, double *wr, double *wi);
int aeroel_test_hqr2(int n, double *h, int ldh, int lo, int hi, int wantt, double *z, int ldz, int zlo,
                     int zhi, double *wr, double *wi);
int aeroel_test_hqr_ms(const aeroel_allocator *al, int n, double *h, int ldh, int lo, int hi, int wantt,
                       double *z, int ldz, int zlo, int zhi, double *wr, double *wi, int itcap, int nmin);
void aeroel_test_schur_vectors(int n, double *t, int ldt, const double *wr, const double *wi, double *q,
                               int ldq, double *work, int blocked);
int aeroel_test_swap_blocks(int nt, double *t, int ldt, double *w, int ldw, int nw, int j, int n1, int n2);
void aeroel_test_transpose(int n, double *a, int lda);
size_t aeroel_test_gemm_ws(void);   /* AEROEL__GEMM_WS, in doubles */
void aeroel_test_gemv(int kern, int nr, int m, const double *a, int lda, const double *x, double *y, int incy,
                      double *acc);
void aeroel_test_refl3_rows_k(int kern, double *r0, double *r1, double *r2, int j0, int j1, double v2, double v3,
                              double t1, double t2, double t3);
void aeroel_test_refl_seq_left(int kern, int nq, const double *rf, double *a, int lda, int roff, int c0, int c1);
int aeroel_test_rf(void);   /* AEROEL__RF, doubles per recorded reflector */
double aeroel_test_house(int m, double *alpha, double *x, int inc);
void aeroel_test_hessenberg_unblocked_k(int kern, int n, double *a, int lda, int lo, int hi, int kstart, int full,
                                        double *tau, double *work);
#ifdef __cplusplus
}
#endif
#endif
