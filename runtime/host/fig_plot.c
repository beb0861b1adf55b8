/*
 * ssi host: gnuplot panels, their groups and DIR/index.html for `ssi
 * figures` (fig_plot.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fig_plot.h"
#include "options.h"
#include "outdir.h"

#define MAX_PANELS 64
#define MAX_GROUPS 24

/* Colour-blind-safe palette (Okabe-Ito) and black. */
static const char *const palette[] = {
    "#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9",
    "#000000"
};
#define NPALETTE ((int)(sizeof palette / sizeof palette[0]))

typedef struct fig_panel {
    char id[48];
    char data[48];        /* its CSV is data.csv                         */
    int group;
    char caption[768];    /* HTML-ready text (copied verbatim)           */
    int skipped;          /* 1: not drawn; caption is the plain reason   */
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

struct ssi_plot {
    const char *outdir, *gnuplot;
    fig_panel panels[MAX_PANELS];
    int npanels, nskipped;
    fig_group groups[MAX_GROUPS];
    int ngroups;
    int cur_group;        /* group of the next panel                      */
    int failed;           /* a file could not be written: stop           */
    gp_job jobs[MAX_JOBS];
    int njobs;
};

static int wait_job(ssi_plot *x);

/* "DIR/name" into buf; -1 if it does not fit. */
static int join_path(char *buf, size_t len, const char *dir, const char *name)
{
    int n = snprintf(buf, len, "%s/%s", dir, name);
    return (n < 0 || (size_t)n >= len) ? -1 : 0;
}

int ssi_plot_csv(ssi_plot *x, const char *id, ssi_out *out)
{
    char name[64], path[4096];

    snprintf(name, sizeof name, "%s.csv", id);
    if (join_path(path, sizeof path, x->outdir, name) != 0) {
        ssi_opt_error("--out: path too long");
        return -1;
    }
    ssi_outdir_track(path);
    return ssi_out_open(out, path);
}

static int write_gp(ssi_plot *x, const char *id, const char *data, const char *title,
                    const char *xlabel, const char *ylabel, double xmin,
                    double xmax, const ssi_plot_line *l, int nl)
{
    char name[64], path[4096];
    ssi_out out;
    int i;

    snprintf(name, sizeof name, "%s.gp", id);
    if (join_path(path, sizeof path, x->outdir, name) != 0) {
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
            id, data, id, id, id, title, xlabel, ylabel, xmin, xmax);
    fputs("plot", out.fp);
    for (i = 0; i < nl; ++i)
        fprintf(out.fp,
                "%s \\\n  \"%s.csv\" every ::1 using ($1==%d ? $%d : 1/0):%d "
                "with %s lw 2 lc rgb \"%s\" dt %d title \"%s\"",
                i ? "," : "", data, l[i].series, l[i].col_x, l[i].col_y,
                l[i].points == SSI_PLOT_POINTS        ? "points pt 7 ps 0.8"
                : l[i].points == SSI_PLOT_LINESPOINTS ? "linespoints pt 7 ps 0.6"
                                                      : "lines",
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
static int job_path(const ssi_plot *x, const gp_job *j, int k, char *buf,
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
    return join_path(buf, len, x->outdir, name);
}

/*
 * Start `gnuplot -e 'png_out=...; svg_out=...' ID.gp` in the output
 * directory without waiting: the images go to temporaries that
 * finish_job renames into place only when gnuplot succeeded, and
 * gnuplot's stderr to a temporary whose first line goes into the one-line
 * error of a failure.  Up to MAX_JOBS run at once, so plotting overlaps
 * the computation of the next figure.
 */
static int start_job(ssi_plot *x, const char *id)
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
        if (chdir(x->outdir) != 0)
            _exit(126);
        execlp(x->gnuplot, x->gnuplot, "-e", assign, script,
               (char *)NULL);
        _exit(127);
    }
    j->pid = pid;
    ++x->njobs;
    return 0;
}

/* Collect job j (exit status given): rename its images into place, or
 * report its failure.  Temporaries are removed either way. */
static int finish_job(ssi_plot *x, const gp_job *j, int status)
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
                      "pass --gnuplot PROG)", x->gnuplot);
    else if (status != 0)
        ssi_opt_error("figures: gnuplot failed on %s/%s.gp: %s",
                      x->outdir, j->id, err[0] ? err : "no image written");
    return -1;
}

/* Wait for any running job and finish it; 0, or -1 if it failed. */
static int wait_job(ssi_plot *x)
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
static int probe_gnuplot(const char *gnuplot)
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
        execlp(gnuplot, gnuplot, "-e", "exit", (char *)NULL);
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
                      "pass --gnuplot PROG)", gnuplot);
    else
        ssi_opt_error("--gnuplot: '%s -e exit' failed (status %d)",
                      gnuplot, status);
    return -1;
}

/* Wait for every running job; 0 when all succeeded. */
static int wait_all(ssi_plot *x)
{
    int rc = 0;

    while (x->njobs > 0)
        if (wait_job(x) != 0)
            rc = -1;
    return rc;
}


ssi_plot *ssi_plot_open(const char *outdir, const char *gnuplot)
{
    ssi_plot *x;

    if (probe_gnuplot(gnuplot) != 0)
        return NULL;
    x = calloc(1, sizeof *x);
    if (x == NULL) {
        ssi_opt_error("figures: out of memory");
        return NULL;
    }
    x->outdir = outdir;
    x->gnuplot = gnuplot;
    return x;
}

static fig_panel *new_panel(ssi_plot *x, const char *id)
{
    fig_panel *p;

    if (x->npanels >= MAX_PANELS)
        return NULL;
    p = &x->panels[x->npanels++];
    p->group = x->cur_group;
    snprintf(p->id, sizeof p->id, "%s", id);
    return p;
}

void ssi_plot_group(ssi_plot *x, const char *title, const char *caption)
{
    fig_group *g;

    if (x->ngroups >= MAX_GROUPS)
        return;
    g = &x->groups[x->ngroups];
    x->cur_group = x->ngroups++;
    snprintf(g->title, sizeof g->title, "%s", title);
    snprintf(g->caption, sizeof g->caption, "%s", caption);
}

int ssi_plot_ngroups(const ssi_plot *x)
{
    return x->ngroups;
}

void ssi_plot_set_group(ssi_plot *x, int g)
{
    if (g >= 0 && g < x->ngroups)
        x->cur_group = g;
}

int ssi_plot_panel(ssi_plot *x, const char *id, const char *data, const char *title,
                   const char *xlabel, const char *ylabel, double xmin, double xmax,
                   const ssi_plot_line *l, int nl, const char *caption)
{
    fig_panel *p;

    if (x->failed)
        return -1;
    if (data == NULL)
        data = id;
    if (write_gp(x, id, data, title, xlabel, ylabel, xmin, xmax, l, nl) != 0 ||
        start_job(x, id) != 0) {
        x->failed = 1;
        return -1;
    }
    p = new_panel(x, id);
    if (p != NULL) {
        snprintf(p->data, sizeof p->data, "%s", data);
        snprintf(p->caption, sizeof p->caption, "%s", caption);
    }
    return 0;
}

void ssi_plot_skip(ssi_plot *x, const char *id, const char *reason, int quiet)
{
    fig_panel *p = new_panel(x, id);

    if (!quiet)
        fprintf(stderr, "ssi: figures: panel %s skipped: %s\n", id, reason);
    if (p == NULL)
        return;
    p->skipped = 1;
    ++x->nskipped;
    snprintf(p->caption, sizeof p->caption, "%s", reason);
}

int ssi_plot_panels(const ssi_plot *x)
{
    return x->npanels - x->nskipped;
}

int ssi_plot_skipped(const ssi_plot *x)
{
    return x->nskipped;
}

int ssi_plot_failed(const ssi_plot *x)
{
    return x->failed;
}

void ssi_plot_fail(ssi_plot *x)
{
    x->failed = 1;
}

static void html_text(FILE *fp, const char *s)
{
    for (; *s; ++s)
        switch (*s) {
        case '<': fputs("&lt;", fp); break;
        case '>': fputs("&gt;", fp); break;
        case '&': fputs("&amp;", fp); break;
        case '"': fputs("&quot;", fp); break;
        default: fputc(*s, fp); break;
        }
}

/* Captions are ours and may hold entities and <sub>: copied verbatim;
 * skip reasons are plain text. */
static int write_index(ssi_plot *x, const char *title, const char *intro)
{
    char path[4096];
    ssi_out out;
    int g, i;

    if (join_path(path, sizeof path, x->outdir, "index.html") != 0) {
        ssi_opt_error("--out: path too long");
        return -1;
    }
    ssi_outdir_track(path);
    if (ssi_out_open(&out, path) != 0)
        return -1;
    fprintf(out.fp, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n"
                    "<meta charset=\"utf-8\">\n"
                    "<title>%s</title>\n"
                    "<style>body{font-family:sans-serif;max-width:1900px;margin:1em "
                    "auto;padding:0 1em}figure{display:inline-block;width:1000px;"
                    "margin:0.5em;vertical-align:top}figure img{width:100%%}"
                    "figcaption{font-size:0.95em}.files{font-size:0.85em}"
                    ".skipped{color:#a00}</style>\n"
                    "</head>\n<body>\n"
                    "<h1>Steady-state response of a bilinear asymmetric building on a "
                    "flexible foundation</h1>\n<p>%s</p>\n", title, intro);
    for (g = 0; g < x->ngroups; ++g) {
        const fig_group *gr = &x->groups[g];
        fputs("<section>\n<h2>", out.fp);
        html_text(out.fp, gr->title);
        fprintf(out.fp, "</h2>\n<p>%s</p>\n", gr->caption);
        for (i = 0; i < x->npanels; ++i) {
            const fig_panel *p = &x->panels[i];
            if (p->group != g)
                continue;
            if (p->skipped) {
                fprintf(out.fp, "<p class=\"skipped\" id=\"%s\">Panel %s not drawn: ", p->id,
                        p->id);
                html_text(out.fp, p->caption);
                fputs("</p>\n", out.fp);
                continue;
            }
            fprintf(out.fp,
                    "<figure id=\"%s\">\n<img src=\"%s.png\" alt=\"%s\">\n"
                    "<figcaption>%s <span class=\"files\">[<a "
                    "href=\"%s.png\">PNG</a> | <a href=\"%s.svg\">SVG</a> | "
                    "<a href=\"%s.csv\">CSV</a> | <a href=\"%s.gp\">gnuplot"
                    "</a>]</span></figcaption>\n</figure>\n",
                    p->id, p->id, p->id, p->caption, p->id, p->id, p->data, p->id);
        }
        fputs("</section>\n", out.fp);
    }
    fputs("</body>\n</html>\n", out.fp);
    return ssi_out_commit(&out);
}

int ssi_plot_close(ssi_plot *x, const char *title, const char *intro)
{
    int rc = 0;

    if (wait_all(x) != 0 || x->failed || write_index(x, title, intro) != 0)
        rc = -1;
    free(x);
    return rc;
}
