/*
 * ssi embedded: semihosting firmware that measures the stack of one Newton
 * solve, a grid-sweep step and a continuation step, then sweeps every case
 * of cases.c on a grid, traces case 0 by pseudo-arclength continuation and
 * prints the records the host reference (tests/embedded/host_ref.c) checks.
 */
#include <stdint.h>

#include "cases.h"
#include "ssi_continuation.h"
#include "report.h"
#include "semihost.h"
#include "sweep.h"

#ifndef SSI_EMB_TARGET
#define SSI_EMB_TARGET "unknown"
#endif

#ifdef SSI_SINGLE
#define SSI_EMB_REAL "float"
#else
#define SSI_EMB_REAL "double"
#endif

extern uint32_t __stack_limit[];

/* ---- stack high-water mark by painting ---------------------------------- */
#define PAINT_WORDS 2048u            /* 8 KiB below the probe's frame */
#define PAINT 0xA5C3E1F7u

/*
 * Paint the stack below the current frame, call fn(arg), and return how
 * many bytes below the caller's stack pointer fn touched.  The painting
 * writes only below sp and calls nothing, so the callee's frames start
 * exactly at the sp read here.  Returns 0 if the probe does not fit.
 */
static uint32_t __attribute__((noinline))
stack_probe(void (*fn)(void *), void *arg)
{
    uint32_t *sp, *lo, *q;

    __asm__ volatile("mov %0, sp" : "=r"(sp));
    lo = sp - PAINT_WORDS;
    if (lo < __stack_limit)
        return 0u;
    for (q = lo; q < sp; q++)
        *(volatile uint32_t *)q = PAINT;
    fn(arg);
    for (q = lo; q < sp && *(volatile uint32_t *)q == PAINT; q++)
        ;
    return (uint32_t)((uintptr_t)sp - (uintptr_t)q);
}

struct probe_ctx {
    const ssi_model *m;
    ssi_real p[SSI_NP];
    ssi_real z[4];
    int rc;
};

/* One full Newton solve near the first resonance from the linear guess:
 * the deepest path (LU, line search, residual with Jacobian). */
static void probe_newton(void *arg)
{
    struct probe_ctx *c = (struct probe_ctx *)arg;

    c->rc = ssi_newton_solve(c->m, c->p, SSI_C(1.0), c->z,
                             SSI_C(1e-30), 8, 0);
}

static void count_point(const ssi_emb_point *pt, void *ctx)
{
    (void)pt;
    ++*(int *)ctx;
}

/* A short sweep with a silent callback: one sweep step is a warm-started
 * solve plus sub-stepping, so the maximum over the steps is per step. */
static void probe_sweep(void *arg)
{
    struct probe_ctx *c = (struct probe_ctx *)arg;
    ssi_emb_sweep sw;
    int n = 0;

    ssi_emb_sweep_default(&sw);
    sw.npts = 8;
    c->rc = ssi_emb_sweep_run(c->m, c->p, &sw, count_point, &n);
}

/* Continuation from the linear solution at omega_min: init and 20 steps
 * (the maximum over them is the per-step stack). */
static void probe_cont(void *arg)
{
    struct probe_ctx *c = (struct probe_ctx *)arg;
    ssi_cont cs;
    ssi_cont_opts o;
    ssi_cont_point pt;
    int k;

    ssi_cont_opts_default(&o);
    c->rc = ssi_linear_guess(c->m, c->p, o.omega_min, c->z);
    if (c->rc == SSI_SUCCESS)
        c->rc = ssi_cont_init(&cs, c->m, c->p, &o, o.omega_min, c->z, 1, &pt);
    for (k = 0; k < 20 && c->rc == SSI_SUCCESS; k++)
        c->rc = ssi_cont_step(&cs, &pt);
}

static void put_kv(const char *key, long v)
{
    char buf[64], *p = buf;

    p = ssi_emb_put_str(p, key);
    p = ssi_emb_put_int(p, v);
    (void)ssi_emb_put_str(p, "\n");
    ssi_semihost_puts(buf);
}

/* ---- the sweep ------------------------------------------------------------ */
struct print_ctx {
    const char *label;
};

static void print_point(const ssi_emb_point *pt, void *ctx)
{
    const struct print_ctx *pc = (const struct print_ctx *)ctx;
    char buf[SSI_EMB_LINE_MAX];

    ssi_emb_point_text(buf, pc->label, pt);
    ssi_semihost_puts(buf);
    ssi_emb_point_record(buf, pc->label, pt);
    ssi_semihost_puts(buf);
}

/* Trace case 0 by continuation; the records are labelled "cont-<case
 * label>" and followed by "N points=<n> status=<rc>".  The host reference
 * checks them against its own run (double) or reports them (float). */
static void run_continuation(void)
{
    static char label[48];
    struct print_ctx out;
    ssi_inputs in;
    const ssi_model *m;
    ssi_real p[SSI_NP];
    const char *base = ssi_emb_case(0, &m, &in);
    int rc, n = 0;
    char buf[64];

    if (base == 0 || ssi_constants(m, &in, p) != SSI_SUCCESS)
        return;
    (void)ssi_emb_put_str(ssi_emb_put_str(label, "cont-"), base);
    ssi_semihost_puts("C ");
    ssi_semihost_puts(label);
    ssi_semihost_puts(" ");
    ssi_semihost_puts(m->name);
    ssi_semihost_puts(" 0\n");
    out.label = label;
    rc = ssi_emb_cont_run(m, p, SSI_EMB_CONT_MAX_POINTS, print_point, &out, &n);
    (void)ssi_emb_put_int(ssi_emb_put_str(buf, "N points="), n);
    ssi_semihost_puts(buf);
    put_kv(" status=", (long)rc);
}

int main(void)
{
    struct probe_ctx pc;
    struct print_ctx out;
    ssi_emb_sweep sw;
    ssi_inputs in;
    const ssi_model *m;
    const char *label;
    uint32_t used;
    int i, rc, nfail = 0, ncases = 0;

    ssi_semihost_puts("ssi-embedded target=" SSI_EMB_TARGET
                      " real=" SSI_EMB_REAL "\n");

    /* Stack measurements on the first case. */
    label = ssi_emb_case(0, &pc.m, &in);
    if (label == 0 || ssi_constants(pc.m, &in, pc.p) != SSI_SUCCESS ||
        ssi_linear_guess(pc.m, pc.p, SSI_C(1.0), pc.z) != SSI_SUCCESS) {
        ssi_semihost_puts("ERROR: case 0 unusable\n");
        return 1;
    }
    used = stack_probe(probe_newton, &pc);
    put_kv("S newton_solve ", (long)used);
    /* ftol = 1e-30 is unreachable, so the probe runs all 8 iterations (or
     * ends in the line search near round-off): any status is fine here. */
    if (used == 0u)
        return 1;
    used = stack_probe(probe_sweep, &pc);
    put_kv("S sweep_step ", (long)used);
    if (used == 0u || pc.rc != 0)
        return 1;
    used = stack_probe(probe_cont, &pc);
    {
        char buf[64];

        /* A failing continuation is reported (and checked against the
         * host for double by host_ref), not fatal: the grid sweeps are. */
        (void)ssi_emb_put_int(ssi_emb_put_str(buf, "S cont_step "),
                              (long)used);
        ssi_semihost_puts(buf);
        put_kv(" status=", (long)pc.rc);
    }
    if (used == 0u)
        return 1;

    ssi_emb_sweep_default(&sw);
    for (i = 0; i < ssi_emb_case_count(); i++) {
        label = ssi_emb_case(i, &m, &in);
        if (label == 0) {
            ssi_semihost_puts("ERROR: case model not registered\n");
            return 1;
        }
        rc = ssi_constants(m, &in, pc.p);
        ssi_semihost_puts("C ");
        ssi_semihost_puts(label);
        ssi_semihost_puts(" ");
        ssi_semihost_puts(m->name);
        put_kv(" ", (long)sw.npts);
        if (rc != SSI_SUCCESS) {
            ssi_semihost_puts("ERROR: ssi_constants: ");
            ssi_semihost_puts(ssi_strerror(rc));
            ssi_semihost_puts("\n");
            return 1;
        }
        out.label = label;
        rc = ssi_emb_sweep_run(m, pc.p, &sw, print_point, &out);
        if (rc < 0)
            return 1;
        nfail += rc;
        ncases++;
    }
    run_continuation();
    put_kv("E cases=", (long)ncases);
    put_kv("E nfail=", (long)nfail);
    return nfail == 0 ? 0 : 1;
}
