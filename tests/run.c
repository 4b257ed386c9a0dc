/* tests/run.c - the aeroel test runner: every group, then one summary line. */
#define AEROEL_IMPLEMENTATION
#include "../aeroel.h"
#include "test.h"

int test_passed, test_failed;

void test_structure(void);
void test_exact(void);
void test_eig(void);
void test_aero(void);
void test_possio(void);
void test_indicial(void);
void test_paper(void);
void test_response(void);
void test_alloc(void);
void test_rational(void);

int main(void)
{
    test_structure();
    test_exact();
    test_eig();
    test_possio();
    test_indicial();
    test_aero();
    test_paper();
    test_response();
    test_alloc();
    test_rational();
    printf("%d passed, %d failed\n", test_passed, test_failed);
    return test_failed ? 1 : 0;
}
