/*
 * ssi core: helpers shared by the core's own modules (Newton and
 * continuation).  Not part of the public API.
 */
#ifndef SSI_INTERNAL_H
#define SSI_INTERNAL_H

#include "ssi_gen.h"

/* 1 if all n entries of v are finite. */
int ssi_all_finite(int n, const ssi_real *v);
/* max |v_i| over n entries (0 for n <= 0). */
ssi_real ssi_maxabs(int n, const ssi_real *v);

#endif
