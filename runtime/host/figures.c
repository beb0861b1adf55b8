/*
 * ssi host: `ssi figures` -- the paper's Figures 4-8 and the figures of its
 * conclusions (G_a, alpha, short structures), computed by continuation
 * (spectrum.h), drawn by gnuplot from one .gp script per panel (PNG + SVG),
 * with the CSV behind every panel and DIR/index.html.  Also the curve and
 * peak helpers of findings.h that findings.c shares.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "findings.h"
#include "outdir.h"
#include "output.h"

/* ======================================================================
 * Curves and peaks (findings.h)
 * ====================================================================== */

void ssi_fig_curve_init(ssi_fig_curve *c)
{
    memset(c, 0, sizeof *c);
    c->status = SSI_SUCCESS;
}

void ssi_fig_curve_free(ssi_fig_curve *c)
{
    int q;

    free(c->omega);
    free(c->s);
    for (q = 0; q < SSI_Q_COUNT; ++q)
        free(c->a[q]);
    free(c->stable);
    ssi_fig_curve_init(c);
}

int ssi_fig_curve_reserve(ssi_fig_curve *c, size_t need)
{
    size_t cap = c->cap ? c->cap : 256;
    int q;
    void *p;

    if (need <= c->cap)
        return 0;
    while (cap < need)
        cap *= 2;
#define GROW(field)                                                      \
    do {                                                                 \
        p = realloc(c->field, cap * sizeof *c->field);                   \
        if (p == NULL)                                                   \
            return -1;                                                   \
        c->field = p;                                                    \
    } while (0)
    GROW(omega);
    GROW(s);
    GROW(stable);
    for (q = 0; q < SSI_Q_COUNT; ++q)
        GROW(a[q]);
#undef GROW
    c->cap = cap;
    return 0;
}

struct collect {
    ssi_fig_curve *c;
    int oom;
};

/* spectrum.h callback: keep converged points with finite amplitudes
 * (A1, A2, A3, A4 = resp[0], resp[2], resp[4], resp[5]). */
static int collect_row(const ssi_spec_row *r, void *user)
{
    struct collect *col = user;
    ssi_fig_curve *c = col->c;
    static const int idx[SSI_Q_COUNT] = {0, 2, 4, 5};
    int q;

    if (r->status != SSI_SUCCESS || !r->have_response) {
        ++c->failures;
        return 0;
    }
    for (q = 0; q < SSI_Q_COUNT; ++q)
        if (!isfinite(r->resp[idx[q]])) {
            ++c->failures;
            return 0;
        }
    if (!isfinite(r->omega) || ssi_fig_curve_reserve(c, c->n + 1) != 0) {
        if (isfinite(r->omega))
            col->oom = 1;
        else
            ++c->failures;
        return col->oom;
    }
    c->omega[c->n] = r->omega;
    c->s[c->n] = r->s;
    for (q = 0; q < SSI_Q_COUNT; ++q)
        c->a[q][c->n] = r->resp[idx[q]];
    c->stable[c->n] = r->stable;
    ++c->n;
    return 0;
}

int ssi_fig_curve_compute(const ssi_model *m, const ssi_inputs *in,
                          double omega_min, double omega_max, ssi_fig_curve *c)
{
    ssi_real p[SSI_NP];
    ssi_spec_opts o;
    struct collect col;
    int st;

    st = ssi_constants(m, in, p);
    if (st != SSI_SUCCESS) {
        c->status = st;
        return st;
    }
    ssi_spec_opts_default(&o);
    o.omega_min = omega_min;
    o.omega_max = omega_max;
    col.c = c;
    col.oom = 0;
    st = ssi_spectrum_cont(m, p, &o, NULL, collect_row, &col, NULL);
    if (col.oom)
        st = SSI_FIG_ENOMEM;
    if (st == SSI_SUCCESS && c->failures > 0)
        st = SSI_EMAXITER;
    c->status = st;
    return st;
}

/* Value at x of the parabola through (x[k], y[k]), k = 0..2 (Lagrange). */
static double lagrange3(const double *x, const double *y, double t)
{
    return y[0] * (t - x[1]) * (t - x[2]) / ((x[0] - x[1]) * (x[0] - x[2])) +
           y[1] * (t - x[0]) * (t - x[2]) / ((x[1] - x[0]) * (x[1] - x[2])) +
           y[2] * (t - x[0]) * (t - x[1]) / ((x[2] - x[0]) * (x[2] - x[1]));
}

/*
 * Refine the maximum at point i by the parabola in arclength through
 * points i-1, i, i+1 (omega is interpolated the same way, so a maximum near
 * a fold, where omega(s) turns, is placed correctly).  Kept at point i when
 * the three s are not increasing or the parabola does not open downwards.
 */
static void refine_max(const ssi_fig_curve *c, int q, size_t i,
                       ssi_fig_peak *pk)
{
    double x[3], y[3], w[3], a2, b, sv;

    pk->omega = c->omega[i];
    pk->value = c->a[q][i];
    if (i == 0 || i + 1 >= c->n)
        return;
    x[0] = c->s[i - 1];
    x[1] = c->s[i];
    x[2] = c->s[i + 1];
    if (!(x[0] < x[1] && x[1] < x[2]))
        return;
    y[0] = c->a[q][i - 1];
    y[1] = c->a[q][i];
    y[2] = c->a[q][i + 1];
    w[0] = c->omega[i - 1];
    w[1] = c->omega[i];
    w[2] = c->omega[i + 1];
    /* Divided differences: y = y1 + b (s - s1) + a2 (s - s1)^2 near s1. */
    a2 = ((y[2] - y[1]) / (x[2] - x[1]) - (y[1] - y[0]) / (x[1] - x[0])) /
         (x[2] - x[0]);
    if (!(a2 < 0.0))
        return;
    b = (y[2] - y[1]) / (x[2] - x[1]) - a2 * (x[2] - x[1]);
    sv = x[1] - b / (2.0 * a2);
    if (!(sv >= x[0] && sv <= x[2]))
        return;
    pk->value = lagrange3(x, y, sv);
    pk->omega = lagrange3(x, w, sv);
}

int ssi_fig_curve_max(const ssi_fig_curve *c, int q, ssi_fig_peak *out)
{
    size_t i, best = 0;

    if (c->n == 0 || q < 0 || q >= SSI_Q_COUNT)
        return -1;
    for (i = 1; i < c->n; ++i)
        if (c->a[q][i] > c->a[q][best])
            best = i;
    refine_max(c, q, best, out);
    out->prominence = out->value;
    return 0;
}

int ssi_fig_curve_peaks(const ssi_fig_curve *c, int q, double min_prom,
                        ssi_fig_peak *out, int cap)
{
    const double *a;
    double gmax, lmin, rmin, prom;
    size_t i, j;
    int count = 0;

    if (c->n < 3 || q < 0 || q >= SSI_Q_COUNT)
        return 0;
    a = c->a[q];
    gmax = a[0];
    for (i = 1; i < c->n; ++i)
        if (a[i] > gmax)
            gmax = a[i];
    for (i = 1; i + 1 < c->n; ++i) {
        /* strict rise into i, no rise out of it: one report per plateau */
        if (!(a[i] > a[i - 1] && a[i] >= a[i + 1]))
            continue;
        /* Topographic prominence: the lowest ground on each side before
         * higher ground (or the end of the curve); the peak stands
         * prominence above the higher of the two. */
        lmin = a[i];
        for (j = i; j-- > 0 && a[j] <= a[i];)
            if (a[j] < lmin)
                lmin = a[j];
        rmin = a[i];
        for (j = i + 1; j < c->n && a[j] <= a[i]; ++j)
            if (a[j] < rmin)
                rmin = a[j];
        prom = a[i] - (lmin > rmin ? lmin : rmin);
        if (prom < min_prom * gmax)
            continue;
        if (count < cap) {
            refine_max(c, q, i, &out[count]);
            out[count].prominence = prom;
        }
        ++count;
    }
    return count;
}

int ssi_fig_ductility(const ssi_model *m, const ssi_inputs *in,
                      double omega_min, double omega_max, ssi_peak *out)
{
    ssi_real p[SSI_NP];
    ssi_spec_opts o;
    int st;

    memset(out, 0, sizeof *out);
    st = ssi_constants(m, in, p);
    if (st != SSI_SUCCESS) {
        out->status = st;
        return st;
    }
    ssi_spec_opts_default(&o);
    o.omega_min = omega_min;
    o.omega_max = omega_max;
    st = ssi_peak_ductility(m, p, &o, out);
    if (st == SSI_SUCCESS &&
        !(isfinite(out->mu[0]) && isfinite(out->mu[1]) &&
          isfinite(out->omega[0]) && isfinite(out->omega[1])))
        st = SSI_ENONFINITE;
    out->status = st;
    return st;
}

/* ======================================================================
 * Figures
 * ====================================================================== */

#define MAX_PANELS 40
#define MAX_SERIES 12
#define OT_MIN 0.5   /* Omega_theta range of Figs 5 and 8: Table 1's     */
#define OT_MAX 2.0   /* torsionally weak 0.5 up past its stiff 1.5       */

/* Colour-blind-safe palette (Okabe-Ito) and black. */
static const char *const palette[] = {
    "#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9",
    "#000000"
};
#define NPALETTE ((int)(sizeof palette / sizeof palette[0]))

/* One curve of a panel: its inputs, key text and line style, and the data:
 * a spectrum, or peak ductility over the Omega_theta grid. */
typedef struct fig_series {
    char key[128];        /* gnuplot key, UTF-8 enhanced text            */
    char label[96];       /* CSV label, ASCII, no commas                 */
    ssi_inputs in;
    int color, dash;
    ssi_fig_curve c;      /* spectrum series                             */
    int n;                /* ductility series: points computed           */
    double *ot;           /* Omega_theta of each point                   */
    ssi_peak *pk;         /* peak ductility at each point                */
} fig_series;

typedef struct fig_panel {
    char id[48];
    int group;            /* index into fig_ctx.groups                   */
    char caption[768];    /* HTML-ready text (escaped when written)      */
} fig_panel;

typedef struct fig_group {
    char title[160];
    char caption[2048];
} fig_group;

/* A running gnuplot. */
typedef struct gp_job {
    char id[48];
    pid_t pid;
    int slot;             /* clean-up slot of pid (output.h)             */
} gp_job;

/* Concurrent gnuplot processes (each is mostly single-threaded). */
#define MAX_JOBS 4

typedef struct fig_ctx {
    const ssi_model *m;
    const ssi_inputs *base;
    const ssi_figures_opts *o;
    ssi_figures_stats *st;
    fig_panel panels[MAX_PANELS];
    int npanels;
    fig_group groups[16];
    int ngroups;
    int cur_group;        /* group of the next panel                      */
    int failed;           /* a file could not be written: stop           */
    gp_job jobs[MAX_JOBS];
    int njobs;
} fig_ctx;

static int wait_job(fig_ctx *x);

/* "DIR/name" into buf; -1 if it does not fit. */
static int join_path(char *buf, size_t len, const char *dir, const char *name)
{
    int n = snprintf(buf, len, "%s/%s", dir, name);
    return (n < 0 || (size_t)n >= len) ? -1 : 0;
}

static void put_num(FILE *fp, double x)
{
    char buf[40];

    ssi_opt_format_double(buf, sizeof buf, x);
    fputs(buf, fp);
}

static void fig_series_init(fig_series *s, const ssi_inputs *in, int color,
                            int dash, const char *key, const char *label)
{
    memset(s, 0, sizeof *s);
    s->in = *in;
    s->color = color;
    s->dash = dash;
    snprintf(s->key, sizeof s->key, "%s", key);
    snprintf(s->label, sizeof s->label, "%s", label);
    ssi_fig_curve_init(&s->c);
}

static void fig_series_free(fig_series *s, int n)
{
    int i;

    for (i = 0; i < n; ++i) {
        ssi_fig_curve_free(&s[i].c);
        free(s[i].ot);
        free(s[i].pk);
        s[i].ot = NULL;
        s[i].pk = NULL;
    }
}

static void compute_spectra(fig_ctx *x, fig_series *s, int n)
{
    int i;

    for (i = 0; i < n; ++i) {
        int st = ssi_fig_curve_compute(x->m, &s[i].in, x->o->omega_min,
                                       x->o->omega_max, &s[i].c);
        ++x->st->spectra;
        x->st->points += (long)s[i].c.n;
        x->st->failures += s[i].c.failures;
        if (st != SSI_SUCCESS && s[i].c.failures == 0)
            ++x->st->failures;  /* stopped early without a failed row */
        if (st != SSI_SUCCESS && !x->o->quiet)
            fprintf(stderr, "ssi: figures: spectrum '%s': %s (%lu points "
                    "kept)\n", s[i].label,
                    st == SSI_FIG_ENOMEM ? "out of memory" : ssi_strerror(st),
                    (unsigned long)s[i].c.n);
    }
}

/* Peak ductility of every series over the Omega_theta grid; grid points
 * where the series' ebar is not below Omega_theta (eq. (27) has no eta)
 * are left out. */
static int compute_ductility(fig_ctx *x, fig_series *s, int n)
{
    int i, k, npts = x->o->ot_points;

    for (i = 0; i < n; ++i) {
        s[i].ot = malloc((size_t)npts * sizeof *s[i].ot);
        s[i].pk = malloc((size_t)npts * sizeof *s[i].pk);
        if (s[i].ot == NULL || s[i].pk == NULL) {
            ssi_opt_error("figures: out of memory");
            return -1;
        }
        s[i].n = 0;
        for (k = 0; k < npts; ++k) {
            ssi_inputs in = s[i].in;
            ssi_peak pk;
            int st;

            in.omega_theta = OT_MIN + (OT_MAX - OT_MIN) * k / (npts - 1);
            if (ssi_inputs_validate(&in, NULL) != SSI_SUCCESS)
                continue;
            st = ssi_fig_ductility(x->m, &in, x->o->omega_min,
                                   x->o->omega_max, &pk);
            x->st->points += pk.points;
            ++x->st->spectra;
            if (st != SSI_SUCCESS) {
                ++x->st->failures;
                if (!x->o->quiet)
                    fprintf(stderr, "ssi: figures: peak ductility '%s' at "
                            "omega-theta=%g: %s\n", s[i].label,
                            in.omega_theta, ssi_strerror(st));
                continue;
            }
            s[i].ot[s[i].n] = in.omega_theta;
            s[i].pk[s[i].n] = pk;
            ++s[i].n;
        }
    }
    return 0;
}

/* ---- CSV ------------------------------------------------------------- */

static const char spec_header[] =
    "curve,label,h_ratio,chi,alpha,ebar,omega_theta,ga,omega,A1,A2,A3,A4,"
    "stable\n";
/* gnuplot columns of spec_header */
#define SPEC_COL_OMEGA 9
#define SPEC_COL_A1 10

static const char duct_header[] =
    "curve,label,h_ratio,chi,alpha,ebar,ga,omega_theta,mu1,omega_mu1,mu2,"
    "omega_mu2\n";
#define DUCT_COL_OT 8
#define DUCT_COL_MU1 9
#define DUCT_COL_MU2 11

static void put_inputs(FILE *fp, const ssi_inputs *in, int with_ot)
{
    put_num(fp, in->h_ratio);
    fputc(',', fp);
    put_num(fp, in->chi);
    fputc(',', fp);
    put_num(fp, in->alpha);
    fputc(',', fp);
    put_num(fp, in->ebar);
    fputc(',', fp);
    if (with_ot) {
        put_num(fp, in->omega_theta);
        fputc(',', fp);
    }
    put_num(fp, in->ga);
}

static int write_csv(fig_ctx *x, const char *id, int ductility,
                     const fig_series *s, int n)
{
    char name[64], path[4096];
    ssi_out out;
    int i, q;
    size_t k;

    snprintf(name, sizeof name, "%s.csv", id);
    if (join_path(path, sizeof path, x->o->outdir, name) != 0) {
        ssi_opt_error("--out: path too long");
        return -1;
    }
    ssi_outdir_track(path);
    if (ssi_out_open(&out, path) != 0)
        return -1;
    fputs(ductility ? duct_header : spec_header, out.fp);
    for (i = 0; i < n; ++i) {
        if (!ductility) {
            for (k = 0; k < s[i].c.n; ++k) {
                fprintf(out.fp, "%d,%s,", i, s[i].label);
                put_inputs(out.fp, &s[i].in, 1);
                fputc(',', out.fp);
                put_num(out.fp, s[i].c.omega[k]);
                for (q = 0; q < SSI_Q_COUNT; ++q) {
                    fputc(',', out.fp);
                    put_num(out.fp, s[i].c.a[q][k]);
                }
                fprintf(out.fp, ",%d\n", s[i].c.stable[k]);
            }
        } else {
            for (k = 0; k < (size_t)s[i].n; ++k) {
                const ssi_peak *pk = &s[i].pk[k];
                fprintf(out.fp, "%d,%s,", i, s[i].label);
                put_inputs(out.fp, &s[i].in, 0);
                fputc(',', out.fp);
                put_num(out.fp, s[i].ot[k]);
                for (q = 0; q < 2; ++q) {
                    fputc(',', out.fp);
                    put_num(out.fp, pk->mu[q]);
                    fputc(',', out.fp);
                    put_num(out.fp, pk->omega[q]);
                }
                fputc('\n', out.fp);
            }
        }
    }
    return ssi_out_commit(&out);
}

/* ---- gnuplot ---------------------------------------------------------- */

typedef struct plot_line {
    int series;           /* curve number in the CSV (column 1)           */
    int col_x, col_y;
    char key[160];
    int color, dash;
    int points;           /* linespoints (ductility) rather than lines    */
} plot_line;

static int write_gp(fig_ctx *x, const char *id, const char *title,
                    const char *xlabel, const char *ylabel, double xmin,
                    double xmax, const plot_line *l, int nl)
{
    char name[64], path[4096];
    ssi_out out;
    int i;

    snprintf(name, sizeof name, "%s.gp", id);
    if (join_path(path, sizeof path, x->o->outdir, name) != 0) {
        ssi_opt_error("--out: path too long");
        return -1;
    }
    ssi_outdir_track(path);
    if (ssi_out_open(&out, path) != 0)
        return -1;
    fprintf(out.fp,
            "# %s: gnuplot script written by `ssi figures`.\n"
            "# Data: %s.csv (one row per point; column 1 numbers the curve).\n"
            "# Rerun from this directory: gnuplot %s.gp\n"
            "if (!exists(\"png_out\")) png_out = \"%s.png\"\n"
            "if (!exists(\"svg_out\")) svg_out = \"%s.svg\"\n"
            "set encoding utf8\n"
            "set datafile separator \",\"\n"
            "set title \"%s\"\n"
            "set xlabel \"%s\"\n"
            "set ylabel \"%s\"\n"
            "set xrange [%g:%g]\n"
            "set yrange [0:*]\n"
            "set grid\n"
            "set key outside right top box samplen 3\n"
            "set terminal pngcairo size 1000,560 enhanced font \"Sans,11\"\n"
            "set output png_out\n",
            id, id, id, id, id, title, xlabel, ylabel, xmin, xmax);
    fputs("plot", out.fp);
    for (i = 0; i < nl; ++i)
        fprintf(out.fp,
                "%s \\\n  \"%s.csv\" every ::1 using ($1==%d ? $%d : 1/0):%d "
                "with %s lw 2 lc rgb \"%s\" dt %d title \"%s\"",
                i ? "," : "", id, l[i].series, l[i].col_x, l[i].col_y,
                l[i].points ? "linespoints pt 7 ps 0.6" : "lines",
                palette[l[i].color % NPALETTE], 1 + l[i].dash % 5, l[i].key);
    fputs("\nset terminal svg size 1000,560 enhanced font \"Sans,11\" "
          "background rgb \"white\"\n"
          "set output svg_out\n"
          "replot\n"
          "unset output\n", out.fp);
    return ssi_out_commit(&out);
}

/* Does path hold a file of at least min bytes? */
static int file_size_ok(const char *path, long min)
{
    struct stat sb;

    return stat(path, &sb) == 0 && S_ISREG(sb.st_mode) && sb.st_size >= min;
}

/* Path of file kind k of a job: 0 png tmp, 1 svg tmp, 2 stderr tmp, 3 png,
 * 4 svg (all inside the output directory). */
static int job_path(const fig_ctx *x, const gp_job *j, int k, char *buf,
                    size_t len)
{
    static const char *const ext[5] = {"png", "svg", "gp.err", "png", "svg"};
    char name[128];

    if (k < 0 || k > 4)
        return -1;
    if (k < 3)
        snprintf(name, sizeof name, "%s.%s.tmp.%ld", j->id, ext[k],
                 (long)getpid());
    else
        snprintf(name, sizeof name, "%s.%s", j->id, ext[k]);
    return join_path(buf, len, x->o->outdir, name);
}

/*
 * Start `gnuplot -e 'png_out=...; svg_out=...' ID.gp` in the output
 * directory without waiting: the images go to temporaries that
 * finish_job renames into place only when gnuplot succeeded, and
 * gnuplot's stderr to a temporary whose first line goes into the one-line
 * error of a failure.  Up to MAX_JOBS run at once, so plotting overlaps
 * the computation of the next figure.
 */
static int start_job(fig_ctx *x, const char *id)
{
    char assign[320], script[64], png_tmp[4096], svg_tmp[4096], err_tmp[4096];
    char final[4096];
    gp_job *j;
    pid_t pid;
    int k;

    while (x->njobs >= MAX_JOBS)
        if (wait_job(x) != 0)
            return -1;
    j = &x->jobs[x->njobs];
    snprintf(j->id, sizeof j->id, "%s", id);
    snprintf(script, sizeof script, "%s.gp", id);
    if (job_path(x, j, 0, png_tmp, sizeof png_tmp) != 0 ||
        job_path(x, j, 1, svg_tmp, sizeof svg_tmp) != 0 ||
        job_path(x, j, 2, err_tmp, sizeof err_tmp) != 0) {
        ssi_opt_error("--out: path too long");
        return -1;
    }
    /* An interrupt removes them with the rest of the set (outdir.h). */
    for (k = 0; k < 5; ++k)
        if (job_path(x, j, k, final, sizeof final) == 0)
            ssi_outdir_track(final);
    /* the child runs in the output directory: pass the bare names */
    snprintf(assign, sizeof assign, "png_out='%s'; svg_out='%s'",
             strrchr(png_tmp, '/') + 1, strrchr(svg_tmp, '/') + 1);
    pid = ssi_cleanup_fork(&j->slot);
    if (pid < 0) {
        ssi_opt_error("figures: fork: %s", strerror(errno));
        return -1;
    }
    if (pid == 0) {
        int devnull = open("/dev/null", O_RDWR);
        int err = open(err_tmp, O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (devnull >= 0) {
            dup2(devnull, 0);
            dup2(devnull, 1);
        }
        if (err >= 0)
            dup2(err, 2);
        if (chdir(x->o->outdir) != 0)
            _exit(126);
        execlp(x->o->gnuplot, x->o->gnuplot, "-e", assign, script,
               (char *)NULL);
        _exit(127);
    }
    j->pid = pid;
    ++x->njobs;
    return 0;
}

/* Collect job j (exit status given): rename its images into place, or
 * report its failure.  Temporaries are removed either way. */
static int finish_job(fig_ctx *x, const gp_job *j, int status)
{
    char p[5][4096], err[512] = "";
    FILE *fp;
    int k, ok;

    for (k = 0; k < 5; ++k)
        if (job_path(x, j, k, p[k], sizeof p[k]) != 0) {
            ssi_opt_error("--out: path too long");
            return -1;
        }
    fp = fopen(p[2], "r");
    if (fp != NULL) {
        if (fgets(err, sizeof err, fp) == NULL)
            err[0] = '\0';
        fclose(fp);
    }
    remove(p[2]);
    err[strcspn(err, "\r\n")] = '\0';
    ok = status == 0 && file_size_ok(p[0], 8) && file_size_ok(p[1], 8);
    if (ok)
        for (k = 0; k < 2 && ok; ++k)
            if (rename(p[k], p[k + 3]) != 0) {
                ssi_opt_error("figures: cannot rename '%s' to '%s': %s", p[k],
                              p[k + 3], strerror(errno));
                ok = 0;
                status = 0;
            }
    if (ok)
        return 0;
    remove(p[0]);
    remove(p[1]);
    if (x->failed)
        return -1;  /* one line per run: the first failure says it */
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
        ssi_opt_error("--gnuplot: cannot run '%s' (install gnuplot-nox or "
                      "pass --gnuplot PROG)", x->o->gnuplot);
    else if (status != 0)
        ssi_opt_error("figures: gnuplot failed on %s/%s.gp: %s",
                      x->o->outdir, j->id, err[0] ? err : "no image written");
    return -1;
}

/* Wait for any running job and finish it; 0, or -1 if it failed. */
static int wait_job(fig_ctx *x)
{
    int status, i, rc;
    pid_t pid;

    do
        pid = waitpid(-1, &status, 0);
    while (pid < 0 && errno == EINTR);
    for (i = 0; i < x->njobs; ++i)
        if (x->jobs[i].pid == pid)
            break;
    if (pid < 0 || i == x->njobs) {
        /* nothing of ours left to wait for: give up on the rest */
        ssi_opt_error("figures: waitpid: %s", pid < 0 ? strerror(errno)
                                                      : "unknown child");
        for (i = 0; i < x->njobs; ++i)
            ssi_cleanup_drop(x->jobs[i].slot);
        x->njobs = 0;
        return -1;
    }
    {
        gp_job j = x->jobs[i];
        ssi_cleanup_drop(j.slot);
        x->jobs[i] = x->jobs[--x->njobs];
        rc = finish_job(x, &j, status);
    }
    if (rc != 0)
        x->failed = 1;
    return rc;
}

/* Before any work: can gnuplot be run at all?  `gnuplot -e exit` must
 * exit 0.  0, or -1 with the one-line message printed. */
static int probe_gnuplot(const fig_ctx *x)
{
    int status, slot = -1;
    pid_t pid;

    pid = ssi_cleanup_fork(&slot);
    if (pid < 0) {
        ssi_opt_error("figures: fork: %s", strerror(errno));
        return -1;
    }
    if (pid == 0) {
        int devnull = open("/dev/null", O_RDWR);
        if (devnull >= 0) {
            dup2(devnull, 0);
            dup2(devnull, 1);
            dup2(devnull, 2);
        }
        execlp(x->o->gnuplot, x->o->gnuplot, "-e", "exit", (char *)NULL);
        _exit(127);
    }
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) {
            status = -1;
            break;
        }
    ssi_cleanup_drop(slot);
    if (status == 0)
        return 0;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
        ssi_opt_error("--gnuplot: cannot run '%s' (install gnuplot-nox or "
                      "pass --gnuplot PROG)", x->o->gnuplot);
    else
        ssi_opt_error("--gnuplot: '%s -e exit' failed (status %d)",
                      x->o->gnuplot, status);
    return -1;
}

/* Wait for every running job; 0 when all succeeded. */
static int wait_all(fig_ctx *x)
{
    int rc = 0;

    while (x->njobs > 0)
        if (wait_job(x) != 0)
            rc = -1;
    return rc;
}

static void add_panel(fig_ctx *x, const char *id, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static void add_panel(fig_ctx *x, const char *id, const char *fmt, ...)
{
    fig_panel *p;
    va_list ap;

    if (x->npanels >= MAX_PANELS)
        return;
    p = &x->panels[x->npanels++];
    p->group = x->cur_group;
    snprintf(p->id, sizeof p->id, "%s", id);
    va_start(ap, fmt);
    vsnprintf(p->caption, sizeof p->caption, fmt, ap);
    va_end(ap);
    ++x->st->panels;
}

static void begin_group(fig_ctx *x, const char *title, const char *caption)
{
    fig_group *g;

    if (x->ngroups >= (int)(sizeof x->groups / sizeof x->groups[0]))
        return;
    g = &x->groups[x->ngroups];
    x->cur_group = x->ngroups++;
    snprintf(g->title, sizeof g->title, "%s", title);
    snprintf(g->caption, sizeof g->caption, "%s", caption);
}

static const char *const q_label[SSI_Q_COUNT] = {
    "A_1 = translational amplitude of the floor / δ_y",
    "A_2 = torsional amplitude pθ / δ_y",
    "A_3 = displacement amplitude of element 1 / δ_y",
    "A_4 = displacement amplitude of element 2 / δ_y"
};

/* One spectrum panel: amplitude q of every series against Omega. */
static int spec_panel(fig_ctx *x, const char *id, const char *title, int q,
                      const fig_series *s, int n, const char *caption)
{
    plot_line l[MAX_SERIES];
    int i;

    if (x->failed)
        return -1;
    for (i = 0; i < n; ++i) {
        l[i].series = i;
        l[i].col_x = SPEC_COL_OMEGA;
        l[i].col_y = SPEC_COL_A1 + q;
        snprintf(l[i].key, sizeof l[i].key, "%.150s", s[i].key);
        l[i].color = s[i].color;
        l[i].dash = s[i].dash;
        l[i].points = 0;
    }
    if (write_csv(x, id, 0, s, n) != 0 ||
        write_gp(x, id, title, "Ω = ω/ω_x", q_label[q], x->o->omega_min,
                 x->o->omega_max, l, n) != 0 ||
        start_job(x, id) != 0) {
        x->failed = 1;
        return -1;
    }
    add_panel(x, id, "%s", caption);
    return 0;
}

/* One ductility panel: mu1 (elements & 1) and/or mu2 (elements & 2) of
 * every series against Omega_theta; with both, element 2 is dashed. */
static int duct_panel(fig_ctx *x, const char *id, const char *title,
                      int elements, const fig_series *s, int n,
                      const char *caption)
{
    plot_line l[2 * MAX_SERIES];
    int i, e, nl = 0;

    if (x->failed)
        return -1;
    for (e = 1; e <= 2; ++e) {
        if (!(elements & e))
            continue;
        for (i = 0; i < n; ++i) {
            l[nl].series = i;
            l[nl].col_x = DUCT_COL_OT;
            l[nl].col_y = e == 1 ? DUCT_COL_MU1 : DUCT_COL_MU2;
            if (elements == 3)
                snprintf(l[nl].key, sizeof l[nl].key, "element %d, %.140s", e,
                         s[i].key);
            else
                snprintf(l[nl].key, sizeof l[nl].key, "%.150s", s[i].key);
            l[nl].color = s[i].color;
            l[nl].dash = elements == 3 ? e - 1 : s[i].dash;
            l[nl].points = 1;
            ++nl;
        }
    }
    if (write_csv(x, id, 1, s, n) != 0 ||
        write_gp(x, id, title, "Ω_θ = ω_θ/ω_x",
                 elements == 1 ? "peak ductility μ_1 = max A_3"
                               : "peak ductility μ_1 = max A_3, "
                                 "μ_2 = max A_4",
                 OT_MIN, OT_MAX, l, nl) != 0 ||
        start_job(x, id) != 0) {
        x->failed = 1;
        return -1;
    }
    add_panel(x, id, "%s", caption);
    return 0;
}

/* ---- the figures -------------------------------------------------------- */

static const double chi4[4] = {100.0, 10.0, 5.0, 3.0};
static const double alpha3[3] = {1.0, 0.1, 0.0};
static const char *const alpha_name[3] = {"linear", "bilinear",
                                          "elastoplastic"};

/* Tall (Fig. 4) or short (Fig. 11) structures: A1 and A2 spectra for the
 * four soils of Table 1, one panel per alpha. */
static void fig_soil_spectra(fig_ctx *x, double h, const char *fig,
                             int with_torsion)
{
    fig_series s[4];
    char id[48], title[160], cap[768];
    int a, k, q;

    for (a = 0; a < 3 && !x->failed; ++a) {
        for (k = 0; k < 4; ++k) {
            ssi_inputs in = *x->base;
            char key[96], label[96];
            in.h_ratio = h;
            in.chi = chi4[k];
            in.alpha = alpha3[a];
            snprintf(key, sizeof key, "χ = %g", chi4[k]);
            snprintf(label, sizeof label, "chi=%g alpha=%g", chi4[k],
                     alpha3[a]);
            fig_series_init(&s[k], &in, k, 0, key, label);
        }
        compute_spectra(x, s, 4);
        for (q = 0; q < (with_torsion ? 2 : 1); ++q) {
            snprintf(id, sizeof id, "%s%c-%s", fig, 'a' + q, alpha_name[a]);
            snprintf(title, sizeof title,
                     "%s structures (h_1/R = %g), %s (α = %g): %s",
                     h > 2 ? "Tall" : "Short", h, alpha_name[a], alpha3[a],
                     q ? "torsion A_2" : "translation A_1");
            snprintf(cap, sizeof cap,
                     "(%c) %s displacement of the floor, %s structure "
                     "(&alpha; = %g); &chi; = 100, 10, 5, 3.",
                     'a' + q, q ? "Torsional (A2)" : "Translational (A1)",
                     alpha_name[a], alpha3[a]);
            spec_panel(x, id, title, q, s, 4, cap);
        }
        fig_series_free(s, 4);
    }
}

/* Fig. 5: peak ductility of elements 1 and 2 against Omega_theta for
 * chi = 100, 5, 3; (a) tall, (b) short. */
static void fig5(fig_ctx *x)
{
    static const double chi[3] = {100.0, 5.0, 3.0};
    fig_series s[3];
    char title[160], cap[512];
    int t, k;

    for (t = 0; t < 2 && !x->failed; ++t) {
        double h = t ? 1.0 : 4.0;
        for (k = 0; k < 3; ++k) {
            ssi_inputs in = *x->base;
            char key[64], label[64];
            in.h_ratio = h;
            in.chi = chi[k];
            snprintf(key, sizeof key, "χ = %g", chi[k]);
            snprintf(label, sizeof label, "h_ratio=%g chi=%g", h, chi[k]);
            fig_series_init(&s[k], &in, k, 0, key, label);
        }
        if (compute_ductility(x, s, 3) == 0) {
            snprintf(title, sizeof title,
                     "%s structures (h_1/R = %g): peak ductility demand",
                     t ? "Short" : "Tall", h);
            snprintf(cap, sizeof cap,
                     "(%c) %s structures: element 1 (solid) and element 2 "
                     "(dashed), &chi; = 100, 5, 3.",
                     'a' + t, t ? "Short" : "Tall");
            duct_panel(x, t ? "fig5b" : "fig5a", title, 3, s, 3, cap);
        } else {
            x->failed = 1;
        }
        fig_series_free(s, 3);
    }
}

/* Figs. 6 and 7: element 1 (A3) and element 2 (A4) spectra of tall
 * structures for Omega_theta = 0.5, 1, 1.5 and (chi, ebar) in
 * {5, 100} x {0.4, 0.2, 0.05}. */
static void fig6_7(fig_ctx *x, int group6, int group7)
{
    static const double ot[3] = {0.5, 1.0, 1.5};
    static const double eb[3] = {0.4, 0.2, 0.05};
    static const double chi[2] = {5.0, 100.0};
    fig_series s[6];
    char id[48], title[160], cap[512];
    int t, e, k, f;

    for (t = 0; t < 3 && !x->failed; ++t) {
        int n = 0;
        for (e = 0; e < 3; ++e)
            for (k = 0; k < 2; ++k) {
                ssi_inputs in = *x->base;
                char key[64], label[64];
                in.h_ratio = 4.0;
                in.omega_theta = ot[t];
                in.ebar = eb[e];
                in.chi = chi[k];
                snprintf(key, sizeof key, "χ = %g, ē = %g", chi[k], eb[e]);
                snprintf(label, sizeof label, "chi=%g ebar=%g", chi[k],
                         eb[e]);
                fig_series_init(&s[n++], &in, e, k ? 0 : 1, key, label);
            }
        compute_spectra(x, s, n);
        for (f = 0; f < 2; ++f) {
            x->cur_group = f ? group7 : group6;
            snprintf(id, sizeof id, "fig%d%c", 6 + f, 'a' + t);
            snprintf(title, sizeof title,
                     "Element %d, tall structures, Ω_θ = %g", f + 1, ot[t]);
            snprintf(cap, sizeof cap,
                     "(%c) &Omega;<sub>&theta;</sub> = %g: element %d (A%d); "
                     "solid &chi; = 100, dashed &chi; = 5.",
                     'a' + t, ot[t], f + 1, 3 + f);
            spec_panel(x, id, title, SSI_Q_A3 + f, s, n, cap);
        }
        fig_series_free(s, n);
    }
}

/* Fig. 8: peak ductility of element 1 against Omega_theta for (chi, ebar)
 * in {100, 5} x {0.1, 0.2, 0.3}; (a) tall, (b) short. */
static void fig8(fig_ctx *x)
{
    static const double eb[3] = {0.1, 0.2, 0.3};
    static const double chi[2] = {100.0, 5.0};
    fig_series s[6];
    char title[160], cap[512];
    int t, e, k;

    for (t = 0; t < 2 && !x->failed; ++t) {
        double h = t ? 1.0 : 4.0;
        int n = 0;
        for (e = 0; e < 3; ++e)
            for (k = 0; k < 2; ++k) {
                ssi_inputs in = *x->base;
                char key[64], label[64];
                in.h_ratio = h;
                in.ebar = eb[e];
                in.chi = chi[k];
                snprintf(key, sizeof key, "χ = %g, ē = %g", chi[k], eb[e]);
                snprintf(label, sizeof label, "h_ratio=%g chi=%g ebar=%g", h,
                         chi[k], eb[e]);
                fig_series_init(&s[n++], &in, e, k, key, label);
            }
        if (compute_ductility(x, s, n) == 0) {
            snprintf(title, sizeof title,
                     "%s structures (h_1/R = %g): peak ductility of "
                     "element 1", t ? "Short" : "Tall", h);
            snprintf(cap, sizeof cap,
                     "(%c) %s structures: solid &chi; = 100, dashed &chi; = "
                     "5; &ebar; = 0.1, 0.2, 0.3 by colour.",
                     'a' + t, t ? "Short" : "Tall");
            duct_panel(x, t ? "fig8b" : "fig8a", title, 1, s, n, cap);
        } else {
            x->failed = 1;
        }
        fig_series_free(s, n);
    }
}

/* Figs. 9 and 10 (conclusions, no figure in the paper): A1, A2 and A3
 * spectra of the base structure for several G_a resp. alpha. */
static void fig_vary(fig_ctx *x, int which)
{
    static const double ga[4] = {0.5, 1.0, 2.0, 4.0};
    static const double al[5] = {1.0, 0.5, 0.25, 0.1, 0.0};
    const int n = which ? 5 : 4;
    fig_series s[5];
    char id[48], title[160], cap[512];
    int k, q;

    for (k = 0; k < n; ++k) {
        ssi_inputs in = *x->base;
        char key[64], label[64];
        if (which) {
            in.alpha = al[k];
            snprintf(key, sizeof key, "α = %g", al[k]);
            snprintf(label, sizeof label, "alpha=%g", al[k]);
        } else {
            in.ga = ga[k];
            snprintf(key, sizeof key, "G_a = %g", ga[k]);
            snprintf(label, sizeof label, "ga=%g", ga[k]);
        }
        fig_series_init(&s[k], &in, k, 0, key, label);
    }
    compute_spectra(x, s, n);
    for (q = 0; q < 3; ++q) {
        static const char *const what[3] = {
            "translation of the floor (A1)", "torsion of the floor (A2)",
            "element 1 (A3)"};
        snprintf(id, sizeof id, "fig%d%c", which ? 10 : 9, 'a' + q);
        snprintf(title, sizeof title, "Effect of %s: %s",
                 which ? "the bilinear coefficient α" : "the ground "
                 "acceleration G_a", q == 0 ? "A_1" : q == 1 ? "A_2" : "A_3");
        snprintf(cap, sizeof cap, "(%c) %s; %s.", 'a' + q, what[q],
                 which ? "&alpha; = 1, 0.5, 0.25, 0.1, 0"
                       : "G<sub>a</sub> = 0.5, 1, 2, 4");
        spec_panel(x, id, title, q == 2 ? SSI_Q_A3 : q, s, n, cap);
    }
    fig_series_free(s, n);
}

/* ---- index.html ----------------------------------------------------------- */

static void html_text(FILE *fp, const char *s)
{
    for (; *s; ++s)
        switch (*s) {
        case '<': fputs("&lt;", fp); break;
        case '>': fputs("&gt;", fp); break;
        case '"': fputs("&quot;", fp); break;
        default: fputc(*s, fp); break;
        }
}

/* Captions are ours and may hold entities and <sub>: copied verbatim. */
static int write_index(fig_ctx *x)
{
    char path[4096], v[40];
    const ssi_inputs *b = x->base;
    ssi_out out;
    int g, i;

    if (join_path(path, sizeof path, x->o->outdir, "index.html") != 0) {
        ssi_opt_error("--out: path too long");
        return -1;
    }
    ssi_outdir_track(path);
    if (ssi_out_open(&out, path) != 0)
        return -1;
    fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n"
          "<meta charset=\"utf-8\">\n"
          "<title>ssi: Figures 4-8 of the paper, and the effects of "
          "G<sub>a</sub> and &alpha;</title>\n"
          "<style>body{font-family:sans-serif;max-width:1900px;margin:1em "
          "auto;padding:0 1em}figure{display:inline-block;width:1000px;"
          "margin:0.5em;vertical-align:top}figure img{width:100%}"
          "figcaption{font-size:0.95em}.files{font-size:0.85em}</style>\n"
          "</head>\n<body>\n"
          "<h1>Steady-state response of a bilinear asymmetric building on a "
          "flexible foundation</h1>\n<p>Written by <code>ssi figures</code> "
          "(model variant <code>", out.fp);
    html_text(out.fp, x->m->name);
    fputs("</code>).  Base inputs (each figure overrides what it varies):",
          out.fp);
#define SHOW(label, val)                                                     \
    do {                                                                     \
        ssi_opt_format_double(v, sizeof v, (val));                           \
        fprintf(out.fp, " %s = %s;", label, v);                              \
    } while (0)
    SHOW("h<sub>1</sub>/R", b->h_ratio);
    SHOW("&chi;", b->chi);
    SHOW("&nu;", b->nu);
    SHOW("M<sub>1</sub>/(&pi;R<sup>2</sup>h<sub>1</sub>&rho;)",
         b->density_ratio);
    SHOW("&#275;", b->ebar);
    SHOW("&Omega;<sub>&theta;</sub>", b->omega_theta);
    SHOW("&zeta;<sub>x</sub>", b->zeta_x);
    SHOW("&zeta;<sub>&theta;</sub>", b->zeta_theta);
    SHOW("&alpha;", b->alpha);
    SHOW("G<sub>a</sub>", b->ga);
    SHOW("r/R", b->gyration_ratio);
#undef SHOW
    fprintf(out.fp, " &Omega; from %g to %g.  Curves are the "
            "pseudo-arclength continuation points (all branches, stable or "
            "not); peak ductility is the refined maximum along the curve.  "
            "%d spectra, %ld continuation points, %ld failures.</p>\n",
            x->o->omega_min, x->o->omega_max, x->st->spectra, x->st->points,
            x->st->failures);
    for (g = 0; g < x->ngroups; ++g) {
        const fig_group *gr = &x->groups[g];
        fputs("<section>\n<h2>", out.fp);
        html_text(out.fp, gr->title);
        fprintf(out.fp, "</h2>\n<p>%s</p>\n", gr->caption);
        for (i = 0; i < x->npanels; ++i) {
            const char *id = x->panels[i].id;
            if (x->panels[i].group != g)
                continue;
            fprintf(out.fp,
                    "<figure id=\"%s\">\n<img src=\"%s.png\" alt=\"%s\">\n"
                    "<figcaption>%s <span class=\"files\">[<a "
                    "href=\"%s.png\">PNG</a> | <a href=\"%s.svg\">SVG</a> | "
                    "<a href=\"%s.csv\">CSV</a> | <a href=\"%s.gp\">gnuplot"
                    "</a>]</span></figcaption>\n</figure>\n",
                    id, id, id, x->panels[i].caption, id, id, id, id);
        }
        fputs("</section>\n", out.fp);
    }
    fputs("</body>\n</html>\n", out.fp);
    return ssi_out_commit(&out);
}

int ssi_figures_run(const ssi_model *m, const ssi_inputs *base,
                    const ssi_figures_opts *o, ssi_figures_stats *st)
{
    fig_ctx *x = calloc(1, sizeof *x);
    char cap[2048];
    int rc;

    memset(st, 0, sizeof *st);
    if (x == NULL) {
        ssi_opt_error("figures: out of memory");
        return SSI_EXIT_FAILURE;
    }
    x->m = m;
    x->base = base;
    x->o = o;
    x->st = st;
    if (probe_gnuplot(x) != 0) {
        free(x);
        return SSI_EXIT_FAILURE;
    }

    begin_group(x, "Figure 4. Influence of soil condition on response "
                "spectra of tall structures",
                "Tall structures (h<sub>1</sub>/R = 4) on soils &chi; = 100 "
                "(rigid), 10, 5 and 3 (soft): (a) translational displacement "
                "A<sub>1</sub> and (b) torsional displacement A<sub>2</sub> "
                "of the floor, for linear (&alpha; = 1), bilinear (&alpha; = "
                "0.1) and elasto-plastic (&alpha; = 0) structures.  The "
                "paper draws each quantity in one panel; here each &alpha; "
                "has its own panel so that the elastic peaks (up to ~30) do "
                "not flatten the inelastic ones (~3-7).");
    fig_soil_spectra(x, 4.0, "fig4", 1);

    begin_group(x, "Figure 5. Influence of soil condition on the peak "
                "ductility demand",
                "Peak ductility demand &mu;<sub>1</sub> = max A<sub>3</sub> "
                "of element 1 (far from the centre of stiffness) and "
                "&mu;<sub>2</sub> = max A<sub>4</sub> of element 2 (near) "
                "against &Omega;<sub>&theta;</sub>, for &chi; = 100, 5 and 3: "
                "(a) tall (h<sub>1</sub>/R = 4) and (b) short (h<sub>1</sub>/R "
                "= 1) bilinear structures (base &alpha;).  Each point is the "
                "maximum over &Omega; of one continuation spectrum.");
    fig5(x);

    begin_group(x, "Figure 6. Influence of eccentricity on the displacement "
                "response spectra of element 1",
                "Element 1 amplitude A<sub>3</sub> of tall structures "
                "(h<sub>1</sub>/R = 4) for (a) &Omega;<sub>&theta;</sub> = "
                "0.5, (b) 1.0, (c) 1.5, with &#275; = 0.4, 0.2, 0.05 (colour) "
                "on stiff (&chi; = 100, solid) and soft (&chi; = 5, dashed) "
                "soil.");
    begin_group(x, "Figure 7. Influence of eccentricity on the displacement "
                "response spectra of element 2",
                "Element 2 amplitude A<sub>4</sub>; key as Figure 6.");
    /* Figs 6 and 7 share their spectra: fig6_7 files each panel under
     * its own group (cur_group = 6's or 7's). */
    fig6_7(x, x->ngroups - 2, x->ngroups - 1);
    x->cur_group = x->ngroups - 1;

    begin_group(x, "Figure 8. Influence of eccentricity on the ductility "
                "demand of element 1",
                "Peak ductility &mu;<sub>1</sub> of element 1 against "
                "&Omega;<sub>&theta;</sub> for &#275; = 0.1, 0.2, 0.3 "
                "(colour) on stiff (&chi; = 100, solid) and soft (&chi; = "
                "5, dashed) soil: (a) tall and (b) short structures.");
    fig8(x);
    x->st->paper_points = x->st->points;
    x->st->paper_failures = x->st->failures;
    x->st->paper_spectra = x->st->spectra;

    snprintf(cap, sizeof cap,
             "Not a figure of the paper: the effect of the ground "
             "acceleration stated in its conclusions (Section 6).  Base "
             "structure (inputs above) for G<sub>a</sub> = 0.5, 1, 2, 4.");
    begin_group(x, "Figure 9. Effect of the ground acceleration G_a", cap);
    if (!x->failed)
        fig_vary(x, 0);

    snprintf(cap, sizeof cap,
             "Not a figure of the paper: the effect of the bilinear "
             "coefficient stated in its conclusions (Section 6).  Base "
             "structure for &alpha; = 1 (linear), 0.5, 0.25, 0.1 and 0 "
             "(elasto-plastic).");
    begin_group(x, "Figure 10. Effect of the bilinear coefficient alpha",
                cap);
    if (!x->failed)
        fig_vary(x, 1);

    begin_group(x, "Figure 11. Influence of soil condition on short "
                "structures",
                "Not a figure of the paper: the translational spectra "
                "A<sub>1</sub> of short structures (h<sub>1</sub>/R = 1) "
                "behind its statements on short elastic and short "
                "non-linear buildings (Section 5.1); &chi; = 100, 10, 5, 3.");
    if (!x->failed)
        fig_soil_spectra(x, 1.0, "fig11", 0);

    rc = SSI_EXIT_OK;
    if (wait_all(x) != 0 || x->failed || write_index(x) != 0)
        rc = SSI_EXIT_FAILURE;
    free(x);
    return rc;
}
