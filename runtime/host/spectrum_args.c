/*
 * ssi host: the a:b:n grid and --vary NAME=... parsers and the frequency
 * range check shared by `ssi spectrum`, `peak`, `study` and the figures
 * (spectrum.h).  Bad values get one line naming option, value and range.
 */
#define _POSIX_C_SOURCE 200809L

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "spectrum.h"

/* ---- parsers --------------------------------------------------------------- */
/* Strict: complete, finite, representable; no leading blank. */
static int parse_real(const char *s, size_t len, double *out)
{
    char buf[128], *end;
    double x;

    if (len == 0 || len >= sizeof buf || isspace((unsigned char)s[0]))
        return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    errno = 0;
    x = strtod(buf, &end);
    if (end == buf || *end != '\0' || errno == ERANGE || !isfinite(x))
        return -1;
    *out = x;
    return 0;
}

int ssi_parse_count(const char *s, size_t len, long lo, long hi, long *out)
{
    char buf[32], *end;
    long v;
    size_t i;

    if (len == 0 || len >= sizeof buf)
        return -1;
    for (i = 0; i < len; i++)
        if (!isdigit((unsigned char)s[i]))
            return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    errno = 0;
    v = strtol(buf, &end, 10);
    if (*end != '\0' || errno == ERANGE || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

/* "a:b:n" -> a, b, n (no range check on a, b beyond finiteness). */
static int split_grid(const char *arg, double *a, double *b, long *n,
                      long nmax)
{
    const char *c1 = strchr(arg, ':'), *c2;

    if (c1 == NULL)
        return -1;
    c2 = strchr(c1 + 1, ':');
    if (c2 == NULL || strchr(c2 + 1, ':') != NULL)
        return -1;
    if (parse_real(arg, (size_t)(c1 - arg), a) != 0 ||
        parse_real(c1 + 1, (size_t)(c2 - c1 - 1), b) != 0 ||
        ssi_parse_count(c2 + 1, strlen(c2 + 1), 2, nmax, n) != 0)
        return -1;
    return 0;
}

int ssi_parse_grid(const char *opt, const char *arg, ssi_grid *g)
{
    double a, b;
    long n;

    if (arg == NULL || split_grid(arg, &a, &b, &n, SSI_GRID_MAX_N) != 0 ||
        !(a > 0.0) || !(b > a)) {
        ssi_opt_error("--%s: invalid value '%s': expected a:b:n with "
                      "0 < a < b < inf and integer n in [2, %ld]",
                      opt, arg != NULL ? arg : "", SSI_GRID_MAX_N);
        return -1;
    }
    g->a = a;
    g->b = b;
    g->n = n;
    return 0;
}

static int vary_in_range(int id, double x, double omega_theta)
{
    double lo, hi;
    int lc, hc;

    (void)ssi_input_range(id, &lo, &lc, &hi, &hc);
    if (id == SSI_IN_EBAR) {
        hi = omega_theta;
        hc = 0;
    }
    return (lc ? x >= lo : x > lo) && (hc ? x <= hi : x < hi);
}

/* "(0, inf)" style text for the message. */
static void range_text(int id, char *buf, size_t len)
{
    double lo, hi;
    int lc, hc;
    char l[40], h[40];

    (void)ssi_input_range(id, &lo, &lc, &hi, &hc);
    ssi_opt_format_double(l, sizeof l, lo);
    if (id == SSI_IN_EBAR)
        snprintf(h, sizeof h, "omega-theta");
    else if (isinf(hi))
        snprintf(h, sizeof h, "inf");
    else
        ssi_opt_format_double(h, sizeof h, hi);
    snprintf(buf, len, "%c%s, %s%c", lc ? '[' : '(', l, h,
             hc && !isinf(hi) && id != SSI_IN_EBAR ? ']' : ')');
}

int ssi_parse_vary_values(const char *opt, const char *arg, const char *val,
                          const char *range, ssi_vary *v)
{
    if (strchr(val, ':') != NULL) {
        double a, b;
        long n;
        if (split_grid(val, &a, &b, &n, SSI_GRID_MAX_N) != 0 || !(b > a)) {
            ssi_opt_error("--%s: invalid value '%s': expected %s=a:b:n with "
                          "a < b in %s and integer n in [2, %ld]", opt, arg,
                          v->name, range, SSI_GRID_MAX_N);
            return -1;
        }
        v->is_list = 0;
        v->grid.a = a;
        v->grid.b = b;
        v->grid.n = n;
        return 0;
    }
    v->is_list = 1;
    v->nlist = 0;
    for (;;) {
        const char *c = strchr(val, ',');
        size_t len = c != NULL ? (size_t)(c - val) : strlen(val);
        double x;
        if (v->nlist >= SSI_VARY_LIST_MAX || parse_real(val, len, &x) != 0) {
            ssi_opt_error("--%s: invalid value '%s': expected %s=v1,v2,... "
                          "(at most %d numbers in %s)", opt, arg, v->name,
                          SSI_VARY_LIST_MAX, range);
            return -1;
        }
        v->list[v->nlist++] = x;
        if (c == NULL)
            return 0;
        val = c + 1;
    }
}

int ssi_parse_vary(const char *opt, const char *arg, ssi_vary *v)
{
    const char *eq, *val;
    char range[96];
    size_t nl;
    int id = -1, i;
    long k, cnt;

    memset(v, 0, sizeof *v);
    eq = arg != NULL ? strchr(arg, '=') : NULL;
    if (eq == NULL || eq == arg) {
        ssi_opt_error("--%s: invalid value '%s': expected NAME=a:b:n or "
                      "NAME=v1,v2,... with NAME a model option", opt,
                      arg != NULL ? arg : "");
        return -1;
    }
    nl = (size_t)(eq - arg);
    for (i = 0; i < SSI_IN_COUNT; i++) {
        const char *name = ssi_input_range(i, NULL, NULL, NULL, NULL);
        if (name != NULL && strlen(name) == nl && strncmp(name, arg, nl) == 0)
            id = i;
    }
    if (id < 0 || nl >= sizeof v->name) {
        ssi_opt_error("--%s: invalid value '%s': unknown NAME '%.*s': expected "
                      "a numeric model option (e.g. chi, ebar, omega-theta)",
                      opt, arg, (int)(nl < 40 ? nl : 40), arg);
        return -1;
    }
    v->input = id;
    memcpy(v->name, arg, nl);
    v->name[nl] = '\0';
    val = eq + 1;
    range_text(id, range, sizeof range);
    if (ssi_parse_vary_values(opt, arg, val, range, v) != 0)
        return -1;
    /* Range of every value (ebar against omega-theta is checked when the
     * value is applied, since omega-theta may come from another option). */
    cnt = ssi_vary_count(v);
    for (k = 0; k < cnt; k++) {
        double x = ssi_vary_value(v, k);
        if (!vary_in_range(id, x, INFINITY)) {
            char shown[40];
            ssi_opt_format_double(shown, sizeof shown, x);
            ssi_opt_error("--%s: invalid value '%s': %s=%s is outside %s", opt,
                          arg, v->name, shown, range);
            return -1;
        }
    }
    return 0;
}

long ssi_vary_count(const ssi_vary *v)
{
    return v->is_list ? (long)v->nlist : v->grid.n;
}

double ssi_vary_value(const ssi_vary *v, long k)
{
    return v->is_list ? v->list[k] : ssi_grid_value(&v->grid, k);
}

int ssi_vary_apply(ssi_vary *v, long k, const ssi_cli_model *base,
                   ssi_cli_model *out)
{
    *out = *base;
    ssi_opt_format_double(v->text, sizeof v->text, ssi_vary_value(v, k));
    out->arg[v->input] = v->text;
    return ssi_opt_model_finish(out);
}

int ssi_spec_check_range(int have_grid, const char *grid_arg,
                         const char *omin_arg, const char *omax_arg,
                         double omega_min, double omega_max)
{
    if (have_grid && (omin_arg != NULL || omax_arg != NULL)) {
        ssi_opt_error("--grid: invalid value '%s': cannot be combined with "
                      "--omega-min/--omega-max (the grid sets the range)",
                      grid_arg);
        return SSI_EXIT_USAGE;
    }
    if (!(omega_max > omega_min)) {
        char lo[40];
        ssi_opt_format_double(lo, sizeof lo, omega_min);
        ssi_opt_error("--omega-max: invalid value '%s': expected a number in "
                      "(omega-min=%s, inf)",
                      omax_arg != NULL ? omax_arg : "3 (default)", lo);
        return SSI_EXIT_USAGE;
    }
    return SSI_EXIT_OK;
}
