/*
 * host_ref: the host side of the embedded tests.  `run` prints the sweep
 * records the firmware prints (built with ssi_real = float or double);
 * `compare LOG` recomputes every record of a target's log in double and
 * checks A1..A4 to a relative tolerance, plus the log's stack lines.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cases.h"
#include "report.h"
#include "sweep.h"

#define MAX_CASES 16
#define MAX_PTS (SSI_EMB_CONT_MAX_POINTS + 8)
#define LABEL_MAX 48

#ifdef SSI_SINGLE
#define REAL_NAME "float"
#else
#define REAL_NAME "double"
#endif

/* ---- run ------------------------------------------------------------ */
struct out_ctx {
    const char *label;
};

static void print_point(const ssi_emb_point *pt, void *ctx)
{
    const struct out_ctx *oc = (const struct out_ctx *)ctx;
    char buf[SSI_EMB_LINE_MAX];

    ssi_emb_point_text(buf, oc->label, pt);
    fputs(buf, stdout);
    ssi_emb_point_record(buf, oc->label, pt);
    fputs(buf, stdout);
}

static int cmd_run(void)
{
    ssi_emb_sweep sw;
    ssi_inputs in;
    const ssi_model *m;
    ssi_real p[SSI_NP];
    struct out_ctx oc;
    char cl[LABEL_MAX];
    int i, rc, n, nfail = 0;

    printf("ssi-embedded target=host real=%s\n", REAL_NAME);
    ssi_emb_sweep_default(&sw);
    for (i = 0; i < ssi_emb_case_count(); i++) {
        oc.label = ssi_emb_case(i, &m, &in);
        if (oc.label == NULL || ssi_constants(m, &in, p) != SSI_SUCCESS) {
            printf("ERROR: case %d unusable\n", i);
            return 1;
        }
        printf("C %s %s %d\n", oc.label, m->name, sw.npts);
        rc = ssi_emb_sweep_run(m, p, &sw, print_point, &oc);
        if (rc < 0)
            return 1;
        nfail += rc;
    }
    oc.label = ssi_emb_case(0, &m, &in);
    (void)ssi_constants(m, &in, p);
    snprintf(cl, sizeof cl, "cont-%s", oc.label);
    oc.label = cl;
    printf("C %s %s 0\n", cl, m->name);
    rc = ssi_emb_cont_run(m, p, SSI_EMB_CONT_MAX_POINTS, print_point, &oc, &n);
    printf("N points=%d status=%d\n", n, rc);
    printf("E cases=%d\nE nfail=%d\n", ssi_emb_case_count(), nfail);
    return nfail == 0 ? 0 : 1;
}

#ifdef SSI_SINGLE
/* The reference must be double: a float build only produces logs. */
static int cmd_compare(const char *path, double rtol, long stack_max)
{
    (void)path;
    (void)rtol;
    (void)stack_max;
    fputs("host_ref: compare needs the double build\n", stderr);
    return 2;
}
#else
/* ---- compare -------------------------------------------------------- */
struct rec {
    double omega, resp[6];
    int status, iters;
};

struct logcase {
    char label[LABEL_MAX];
    int npts_declared;
    int n;
    struct rec *r;
};

struct log {
    char real[16];
    struct logcase c[MAX_CASES];
    int ncases;
    long stack_newton, stack_sweep, stack_cont;
    int cont_points, cont_status, have_cont;
    int e_cases, e_nfail, have_e;
};

static double from_hex(const char *s, int *ok)
{
    union {
        double d;
        unsigned long long u;
    } v;
    char *end;

    if (strncmp(s, "0x", 2) != 0) {
        *ok = 0;
        return 0.0;
    }
    v.u = strtoull(s + 2, &end, 16);
    if (end != s + 18)
        *ok = 0;
    return v.d;
}

static struct logcase *find_case(struct log *lg, const char *label)
{
    int i;

    for (i = 0; i < lg->ncases; i++)
        if (strcmp(lg->c[i].label, label) == 0)
            return &lg->c[i];
    return NULL;
}

static int parse_log(const char *path, struct log *lg)
{
    FILE *fp = strcmp(path, "-") == 0 ? stdin : fopen(path, "r");
    char line[1024], label[LABEL_MAX], model[32], hx[7][24];
    int lineno = 0, idx, st, it, np, ok, k;
    long v;

    if (fp == NULL) {
        fprintf(stderr, "host_ref: cannot open %s\n", path);
        return -1;
    }
    memset(lg, 0, sizeof *lg);
    lg->stack_newton = lg->stack_sweep = lg->stack_cont = -1;
    while (fgets(line, sizeof line, fp) != NULL) {
        lineno++;
        if (sscanf(line, "ssi-embedded target=%*s real=%15s", lg->real) == 1)
            continue;
        if (sscanf(line, "S newton_solve %ld", &v) == 1) {
            lg->stack_newton = v;
        } else if (sscanf(line, "S sweep_step %ld", &v) == 1) {
            lg->stack_sweep = v;
        } else if (sscanf(line, "S cont_step %ld", &v) == 1) {
            lg->stack_cont = v;
        } else if (sscanf(line, "N points=%d status=%d", &lg->cont_points,
                          &lg->cont_status) == 2) {
            lg->have_cont = 1;
        } else if (sscanf(line, "E cases=%d", &lg->e_cases) == 1) {
            continue;
        } else if (sscanf(line, "E nfail=%d", &lg->e_nfail) == 1) {
            lg->have_e = 1;
        } else if (sscanf(line, "C %47s %31s %d", label, model, &np) == 3) {
            if (lg->ncases == MAX_CASES || find_case(lg, label) != NULL) {
                fprintf(stderr, "host_ref: %s:%d: too many or repeated "
                        "cases\n", path, lineno);
                return -1;
            }
            snprintf(lg->c[lg->ncases].label, LABEL_MAX, "%s", label);
            lg->c[lg->ncases].npts_declared = np;
            lg->c[lg->ncases].r = calloc(MAX_PTS, sizeof(struct rec));
            if (lg->c[lg->ncases].r == NULL)
                return -1;
            lg->ncases++;
        } else if (line[0] == 'P') {
            struct logcase *c;
            struct rec *r;

            if (sscanf(line, "P %47s %d %23s %23s %23s %23s %23s %23s %23s "
                       "%d %d", label, &idx, hx[0], hx[1], hx[2], hx[3],
                       hx[4], hx[5], hx[6], &st, &it) != 11 ||
                (c = find_case(lg, label)) == NULL || idx != c->n ||
                c->n >= MAX_PTS) {
                fprintf(stderr, "host_ref: %s:%d: malformed record\n", path,
                        lineno);
                return -1;
            }
            r = &c->r[c->n++];
            ok = 1;
            r->omega = from_hex(hx[0], &ok);
            for (k = 0; k < 6; k++)
                r->resp[k] = from_hex(hx[k + 1], &ok);
            r->status = st;
            r->iters = it;
            if (!ok) {
                fprintf(stderr, "host_ref: %s:%d: bad hex value\n", path,
                        lineno);
                return -1;
            }
        } else if (strncmp(line, "ERROR", 5) == 0 ||
                   strncmp(line, "FAULT", 5) == 0) {
            fprintf(stderr, "host_ref: target reported: %s", line);
            return -1;
        }
    }
    if (fp != stdin)
        fclose(fp);
    return 0;
}

/* Worst relative error on A1..A4 (resp 0, 2, 4, 5) between two records. */
static double rel_err(const struct rec *t, const ssi_emb_point *h, int *which)
{
    static const int amp[4] = { 0, 2, 4, 5 };
    double worst = 0.0;
    int k;

    for (k = 0; k < 4; k++) {
        double ref = (double)h->resp[amp[k]];
        double e = fabs(t->resp[amp[k]] - ref) / fabs(ref);
        if (!(e <= worst)) { /* NaN propagates as the worst */
            worst = e;
            *which = k + 1;
        }
    }
    return worst;
}

struct cmp_ctx {
    const struct logcase *lc;
    double worst, worst_omega;
    int worst_k, worst_which, nbad_status, n;
};

static void cmp_point(const ssi_emb_point *pt, void *ctx)
{
    struct cmp_ctx *cc = (struct cmp_ctx *)ctx;
    const struct rec *t;
    double e;
    int which = 0;

    if (pt->index >= cc->lc->n)
        return;
    t = &cc->lc->r[pt->index];
    cc->n++;
    if (pt->status != SSI_SUCCESS || t->status != SSI_SUCCESS) {
        cc->nbad_status++;
        return;
    }
    e = rel_err(t, pt, &which);
    /* The omega must be the same too (a continuation run decides it). */
    if (t->omega != (double)pt->omega) {
        double eo = fabs(t->omega - (double)pt->omega) / (double)pt->omega;
        if (eo > e) {
            e = eo;
            which = 0;
        }
    }
    if (!(e <= cc->worst)) {
        cc->worst = e;
        cc->worst_k = pt->index;
        cc->worst_which = which;
        cc->worst_omega = t->omega;
    }
}

static void report(const char *label, const struct cmp_ctx *cc, double rtol,
                   int *fail)
{
    static const char *const names[5] = { "Omega", "A1", "A2", "A3", "A4" };
    int bad = !(cc->worst <= rtol) || cc->nbad_status > 0;

    printf("%-24s points=%-4d worst rel err=%.3e (%s at point %d, W=%.6f)"
           " unconverged=%d  %s\n", label, cc->n, cc->worst,
           names[cc->worst_which], cc->worst_k, cc->worst_omega,
           cc->nbad_status, bad ? "FAIL" : "ok");
    if (bad)
        *fail = 1;
}

static int cmd_compare(const char *path, double rtol, long stack_max)
{
    static struct log lg;
    ssi_emb_sweep sw;
    ssi_inputs in;
    const ssi_model *m;
    ssi_real p[SSI_NP];
    double *om;
    double overall = 0.0;
    int i, k, rc, fail = 0, n;

    if (parse_log(path, &lg) != 0)
        return 1;
    printf("log: real=%s cases=%d\n", lg.real, lg.ncases);
    if (!lg.have_e || lg.e_nfail != 0 ||
        lg.e_cases != ssi_emb_case_count()) {
        printf("FAIL: log incomplete or target reported failures "
               "(E cases=%d nfail=%d)\n", lg.e_cases, lg.e_nfail);
        fail = 1;
    }
    ssi_emb_sweep_default(&sw);
    om = malloc(MAX_PTS * sizeof *om);
    if (om == NULL)
        return 1;

    /* Grid cases: host double solve at exactly the target's Omega values. */
    for (i = 0; i < ssi_emb_case_count(); i++) {
        struct cmp_ctx cc;
        const char *label = ssi_emb_case(i, &m, &in);
        struct logcase *lc = label != NULL ? find_case(&lg, label) : NULL;

        if (lc == NULL || lc->n != sw.npts || lc->npts_declared != sw.npts) {
            printf("FAIL: case %s missing or truncated in the log\n",
                   label != NULL ? label : "?");
            fail = 1;
            continue;
        }
        if (ssi_constants(m, &in, p) != SSI_SUCCESS) {
            free(om);
            return 1;
        }
        for (k = 0; k < lc->n; k++)
            om[k] = lc->r[k].omega;
        sw.omegas = om;
        memset(&cc, 0, sizeof cc);
        cc.lc = lc;
        rc = ssi_emb_sweep_run(m, p, &sw, cmp_point, &cc);
        if (rc != 0) {
            printf("FAIL: host sweep of %s: %d unconverged\n", label, rc);
            fail = 1;
        }
        report(label, &cc, rtol, &fail);
        if (cc.worst > overall)
            overall = cc.worst;
    }

    /* Continuation of case 0. */
    {
        char cl[LABEL_MAX];
        struct cmp_ctx cc;
        const char *label = ssi_emb_case(0, &m, &in);
        struct logcase *lc;

        snprintf(cl, sizeof cl, "cont-%s", label);
        lc = find_case(&lg, cl);
        (void)ssi_constants(m, &in, p);
        memset(&cc, 0, sizeof cc);
        if (lc == NULL || !lg.have_cont || lc->n != lg.cont_points) {
            printf("FAIL: continuation records missing or truncated\n");
            fail = 1;
        } else if (strcmp(lg.real, "double") == 0) {
            /* Same algorithm, same precision: the same points. */
            cc.lc = lc;
            rc = ssi_emb_cont_run(m, p, SSI_EMB_CONT_MAX_POINTS, cmp_point,
                                  &cc, &n);
            printf("continuation: target %d points status %d (%s), host %d "
                   "points status %d\n", lg.cont_points, lg.cont_status,
                   ssi_strerror(lg.cont_status), n, rc);
            if (n != lg.cont_points || rc != lg.cont_status) {
                printf("FAIL: continuation differs from the host's\n");
                fail = 1;
            }
            report(cl, &cc, rtol, &fail);
        } else {
            /* Float: the run's own tolerance (ftol 1e-4) bounds it, so the
             * points are solved in double at their Omega and reported. */
            for (k = 0; k < lc->n; k++)
                om[k] = lc->r[k].omega;
            sw.omegas = om;
            sw.npts = lc->n;
            cc.lc = lc;
            (void)ssi_emb_sweep_run(m, p, &sw, cmp_point, &cc);
            printf("continuation (float, informational): %d points status "
                   "%d (%s), worst rel err on A1..A4 %.3e at W=%.6f\n",
                   lg.cont_points, lg.cont_status,
                   ssi_strerror(lg.cont_status), cc.worst, cc.worst_omega);
        }
    }
    free(om);

    printf("stack (measured on target): newton_solve=%ld sweep_step=%ld "
           "cont_step=%ld bytes\n", lg.stack_newton, lg.stack_sweep,
           lg.stack_cont);
    if (stack_max > 0 && !(lg.stack_newton > 0 && lg.stack_newton <= stack_max)) {
        printf("FAIL: Newton solve stack %ld not in (0, %ld]\n",
               lg.stack_newton, stack_max);
        fail = 1;
    }
    printf("grid sweeps: worst relative error on A1..A4 %.3e (bound %.1e): "
           "%s\n", overall, rtol, fail ? "FAIL" : "PASS");
    for (i = 0; i < lg.ncases; i++)
        free(lg.c[i].r);
    return fail;
}
#endif

int main(int argc, char **argv)
{
    double rtol = 0.0;
    long stack_max = 0;
    int i;

    if (argc >= 2 && strcmp(argv[1], "run") == 0)
        return cmd_run();
    if (argc >= 3 && strcmp(argv[1], "compare") == 0) {
        for (i = 3; i + 1 < argc; i += 2) {
            if (strcmp(argv[i], "--rtol") == 0)
                rtol = strtod(argv[i + 1], NULL);
            else if (strcmp(argv[i], "--stack-max") == 0)
                stack_max = strtol(argv[i + 1], NULL, 10);
            else
                break;
        }
        if (i != argc || !(rtol > 0.0)) {
            fputs("host_ref: compare LOG --rtol R [--stack-max BYTES]\n",
                  stderr);
            return 2;
        }
        return cmd_compare(argv[2], rtol, stack_max);
    }
    fputs("usage: host_ref run | host_ref compare LOG --rtol R "
          "[--stack-max BYTES]\n", stderr);
    return 2;
}
