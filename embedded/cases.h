/*
 * ssi embedded: the parameter cases the firmware sweeps and the host
 * reference recomputes, kept in one table so the two cannot drift apart.
 */
#ifndef SSI_EMB_CASES_H
#define SSI_EMB_CASES_H

#include "ssi_core.h"

/* Number of cases in the table. */
int ssi_emb_case_count(void);

/* Case i: its label, the model variant and Table 1's inputs (defaults with
 * the case's overrides).  Returns the label, or 0 when i is out of range or
 * the case's model is not registered. */
const char *ssi_emb_case(int i, const ssi_model **m, ssi_inputs *in);

#endif
