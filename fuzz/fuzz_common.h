/*
 * fuzz: helpers shared by the libFuzzer harnesses: a byte reader that
 * turns the input into doubles (raw bits or a table of hostile values)
 * and the CHECK macro that turns a broken promise into a crash.
 */
#ifndef SSI_FUZZ_COMMON_H
#define SSI_FUZZ_COMMON_H

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define CHECK(cond, msg)                                                     \
    do {                                                                     \
        if (!(cond)) {                                                       \
            fprintf(stderr, "fuzz CHECK failed: %s (%s:%d)\n", msg,          \
                    __FILE__, __LINE__);                                     \
            abort();                                                         \
        }                                                                    \
    } while (0)

typedef struct fz_reader {
    const uint8_t *p;
    size_t n;
} fz_reader;

static inline unsigned fz_byte(fz_reader *r)
{
    if (r->n == 0)
        return 0u;
    r->n--;
    return *r->p++;
}

/* A double: one selector byte picks a hostile constant, a scaled typical
 * value, or the next 8 raw bytes (any bit pattern, NaN payloads too). */
static inline double fz_double(fz_reader *r, double typical)
{
    static const double special[] = {
        0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 1e-300, -1e-300, 1e300, -1e300,
        DBL_MIN, 4.9406564584124654e-324, -4.9406564584124654e-324, DBL_MAX, -DBL_MAX, DBL_EPSILON,
        FLT_MAX, FLT_MIN, 1e-38, 3.4e38};
    unsigned sel = fz_byte(r);
    uint64_t u = 0;
    double x;
    int i;

    if (sel < 16) {
        switch (sel) {
        case 0: return (double)NAN;
        case 1: return -(double)NAN;
        case 2: return (double)INFINITY;
        case 3: return -(double)INFINITY;
        default: break;
        }
        return special[sel - 4];
    }
    if (sel < 24)
        return special[(sel - 16) + 12];
    if (sel < 128) {
        /* typical * 2^k, k in [-16, 16], with a sign flip for sel odd */
        int k = (int)(fz_byte(r) % 33u) - 16;
        x = ldexp(typical, k) * (1.0 + (double)fz_byte(r) / 256.0);
        return (sel & 1u) ? -x : x;
    }
    if (sel < 192)
        return typical * (0.5 + (double)fz_byte(r) / 128.0);
    for (i = 0; i < 8; i++)
        u = (u << 8) | fz_byte(r);
    memcpy(&x, &u, sizeof x);
    return x;
}

#endif
