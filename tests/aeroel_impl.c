/* tests/aeroel_impl.c - aeroel's implementation, compiled once (build/aeroel-impl.o)
 * and linked into the test programs, which make builds with
 * -DAEROEL_SEPARATE_IMPL. Each of them still defines AEROEL_IMPLEMENTATION
 * itself when compiled on its own (make sanitize, make fuzz, make lint). */
#define AEROEL_IMPLEMENTATION
#include "../aeroel.h"
