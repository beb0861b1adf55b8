/*
 * ssi host: parser for the model options every `ssi` subcommand accepts.
 * Option names, help, defaults and ranges come from one table here plus the
 * core (ssi_inputs_default, ssi_input_range) and the model registry.
 */
#define _POSIX_C_SOURCE 200809L

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "options.h"

#define OPT_VARIANT SSI_OPT_MODEL_FIRST
#define OPT_INPUT(id) (SSI_OPT_MODEL_FIRST + 1 + (id))

/* Indexed by enum ssi_input_id; names are the long options, which are the
 * user-facing interface and so are fixed here rather than taken from the
 * core's ssi_input_range (a core rename must not silently change the CLI). */
static const struct {
    const char *name;
    size_t offset;
    const char *help;
} model_inputs[SSI_IN_COUNT] = {
    {"h-ratio", offsetof(ssi_inputs, h_ratio), "height ratio h1/R"},
    {"chi", offsetof(ssi_inputs, chi), "shear velocity ratio 2 pi Vs/(h1 wx)"},
    {"nu", offsetof(ssi_inputs, nu), "soil Poisson ratio"},
    {"density-ratio", offsetof(ssi_inputs, density_ratio),
     "density ratio M1/(pi R^2 h1 rho)"},
    {"ebar", offsetof(ssi_inputs, ebar), "eccentricity ratio e'/r, eq. (27)"},
    {"omega-theta", offsetof(ssi_inputs, omega_theta),
     "frequency ratio w_theta/w_x"},
    {"zeta-x", offsetof(ssi_inputs, zeta_x), "translational damping ratio"},
    {"zeta-theta", offsetof(ssi_inputs, zeta_theta), "torsional damping ratio"},
    {"alpha", offsetof(ssi_inputs, alpha), "bilinear coefficient"},
    {"ga", offsetof(ssi_inputs, ga), "ground acceleration u_g/(delta_y w_x^2)"},
    {"gyration-ratio", offsetof(ssi_inputs, gyration_ratio),
     "radius of gyration r/R (J1 = M1 r^2)"},
    {"floor-gyration-ratio", offsetof(ssi_inputs, floor_gyration_ratio),
     "floor rotary inertia I1 = M1 (ratio R)^2 (rotary)"},
};

static double *input_field(ssi_inputs *in, int id)
{
    return (double *)(void *)((char *)in + model_inputs[id].offset);
}

void ssi_opt_error(const char *fmt, ...)
{
    va_list ap;

    fputs("ssi: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

void ssi_opt_format_double(char *buf, size_t len, double x)
{
    /* %.17g always round-trips but prints 0.8 as 0.80000000000000004;
     * take the shortest precision that reads back exactly, skipping the
     * exponent forms %g picks for short precisions (100 as "1e+02"). */
    const double ax = fabs(x);
    const int plain = ax == 0.0 || (ax >= 1e-4 && ax < 1e15);
    int prec;

    for (prec = 1; prec < 17; ++prec) {
        snprintf(buf, len, "%.*g", prec, x);
        if (strtod(buf, NULL) == x && !(plain && strchr(buf, 'e') != NULL))
            return;
    }
    snprintf(buf, len, "%.17g", x);
}

/* "(0, inf)", "[0, 0.5)", or with hi_label "[0, omega-theta=1)". */
static void format_range(char *buf, size_t len, double lo, int lo_closed,
                         double hi, int hi_closed, const char *hi_label)
{
    char l[40], h[40];
    const char *hl = h;
    char labelled[80];

    if (isinf(lo))
        snprintf(l, sizeof l, "%sinf", lo < 0 ? "-" : "");
    else
        ssi_opt_format_double(l, sizeof l, lo);
    if (isinf(hi))
        snprintf(h, sizeof h, "%sinf", hi < 0 ? "-" : "");
    else if (isnan(hi))
        h[0] = '\0';
    else
        ssi_opt_format_double(h, sizeof h, hi);
    if (hi_label != NULL) {
        if (h[0] != '\0')
            snprintf(labelled, sizeof labelled, "%s=%s", hi_label, h);
        else
            snprintf(labelled, sizeof labelled, "%s", hi_label);
        hl = labelled;
    }
    /* An infinite end is never attained, whatever the core says. */
    snprintf(buf, len, "%c%s, %s%c", lo_closed && !isinf(lo) ? '[' : '(', l,
             hl, hi_closed && !isinf(hi) ? ']' : ')');
}

/*
 * Every input in its range can still give non-finite model constants (the
 * foundation stiffness and its products overflow): the true range of one
 * input depends on the others.  From a value that builds (good) toward
 * one that does not (bad), find by bisection -- geometric, as the limits
 * lie decades away -- the last value that builds, rounded toward good to
 * 3 digits so that the number printed is itself accepted.  NAN if bad
 * builds after all.
 */
static double constants_limit(const ssi_model *m, const ssi_inputs *in,
                              int id, double good, double bad)
{
    ssi_real p[SSI_NP];
    ssi_inputs t = *in;
    double mid, r;
    char buf[40];
    int k;

    /* bad input by the ranges (ebar >= omega-theta) is not this limit */
    *input_field(&t, id) = bad;
    if (ssi_inputs_validate(&t, NULL) != SSI_SUCCESS ||
        ssi_constants(m, &t, p) == SSI_SUCCESS)
        return NAN;
    for (k = 0; k < 200; ++k) {
        mid = (good > 0.0 && bad > 0.0) ? sqrt(good) * sqrt(bad)
                                        : 0.5 * (good + bad);
        if (mid == good || mid == bad)
            break;
        *input_field(&t, id) = mid;
        if (ssi_constants(m, &t, p) == SSI_SUCCESS)
            good = mid;
        else
            bad = mid;
    }
    /* 3 digits, nudged toward good when rounding crossed the limit */
    for (k = 0; k < 2; ++k) {
        snprintf(buf, sizeof buf, "%.3g",
                 k == 0 ? good : good + (good - bad) * 1e-3 +
                                     (good > bad ? 5e-3 : -5e-3) * good);
        r = strtod(buf, NULL);
        *input_field(&t, id) = r;
        if (ssi_constants(m, &t, p) == SSI_SUCCESS)
            return r;
    }
    return good;
}

/* The message for constants that would not build: blame an input the
 * user gave whose default builds, with its real limit. */
static void constants_error(const ssi_cli_model *mo, int st)
{
    ssi_inputs def, t;
    ssi_real p[SSI_NP];
    double lim, given;
    char shown[40];
    int i;

    ssi_inputs_default(&def);
    for (i = 0; i < SSI_IN_COUNT; ++i) {
        if (mo->arg[i] == NULL)
            continue;
        t = mo->in;
        *input_field(&t, i) = *input_field(&def, i);
        if (ssi_constants(mo->model, &t, p) != SSI_SUCCESS)
            continue;
        t = mo->in;
        given = *input_field(&t, i);
        lim = constants_limit(mo->model, &mo->in, i, *input_field(&def, i),
                              given);
        if (isnan(lim))
            continue;
        ssi_opt_format_double(shown, sizeof shown, lim);
        ssi_opt_error("--%s: invalid value '%s': the model constants are "
                      "not finite %s %s = %s (with the other inputs as "
                      "given)", model_inputs[i].name, mo->arg[i],
                      given > lim ? "above" : "below", model_inputs[i].name,
                      shown);
        return;
    }
    ssi_opt_error("--variant %s: cannot build model constants from these "
                  "inputs: %s", mo->model->name, ssi_strerror(st));
}

static void invalid_value(const char *name, const char *arg,
                          const char *suffix, const char *range)
{
    ssi_opt_error("--%s: invalid value '%s'%s: expected a number in %s", name,
                  arg, suffix, range);
}

/* strtod, but only a complete, finite, representable number counts. */
static int parse_double(const char *arg, double *out)
{
    char *end;
    double x;

    if (arg == NULL || arg[0] == '\0' || isspace((unsigned char)arg[0]))
        return -1;
    errno = 0;
    x = strtod(arg, &end);
    if (end == arg || *end != '\0' || errno == ERANGE || !isfinite(x))
        return -1;
    *out = x;
    return 0;
}

static int in_range(double x, double lo, int lo_closed, double hi,
                    int hi_closed)
{
    int above = lo_closed ? x >= lo : x > lo;
    int below = hi_closed ? x <= hi : x < hi;
    return above && below;
}

int ssi_opt_number(const char *name, const char *arg, double lo,
                   int lo_closed, double hi, int hi_closed, double *out)
{
    double x;
    char range[128];

    if (parse_double(arg, &x) != 0 ||
        !in_range(x, lo, lo_closed, hi, hi_closed)) {
        format_range(range, sizeof range, lo, lo_closed, hi, hi_closed, NULL);
        invalid_value(name, arg != NULL ? arg : "", "", range);
        return -1;
    }
    *out = x;
    return 0;
}

int ssi_opt_integer(const char *name, const char *arg, long lo, long hi,
                    long *out)
{
    double x;

    if (parse_double(arg, &x) != 0 || !(x >= (double)lo && x <= (double)hi) ||
        x != floor(x)) {
        ssi_opt_error("--%s: invalid value '%s': expected an integer in "
                      "[%ld, %ld]", name, arg != NULL ? arg : "", lo, hi);
        return -1;
    }
    *out = (long)x;
    return 0;
}

const char *ssi_opt_input_name(int id)
{
    return id >= 0 && id < SSI_IN_COUNT ? model_inputs[id].name : NULL;
}

double ssi_opt_input_value(const ssi_inputs *in, int id)
{
    return *(const double *)(const void *)((const char *)in + model_inputs[id].offset);
}

static const ssi_model *find_model(const char *name)
{
    int i;

    for (i = 0; i < ssi_model_count; ++i)
        if (ssi_models[i] != NULL && strcmp(ssi_models[i]->name, name) == 0)
            return ssi_models[i];
    return NULL;
}

/* "paper, rotary, rigid" from the registry, so a new variant shows up in
 * every message without touching the host. */
static void print_model_names(FILE *fp)
{
    int i, first = 1;

    for (i = 0; i < ssi_model_count; ++i) {
        if (ssi_models[i] == NULL)
            continue;
        fprintf(fp, "%s%s", first ? "" : ", ", ssi_models[i]->name);
        first = 0;
    }
}

void ssi_opt_model_init(ssi_cli_model *mo)
{
    int i;

    memset(mo, 0, sizeof *mo);
    mo->model = find_model("paper");
    if (mo->model == NULL && ssi_model_count > 0)
        mo->model = ssi_models[0];
    ssi_inputs_default(&mo->in);
    for (i = 0; i < SSI_IN_COUNT; ++i)
        mo->arg[i] = NULL;
}

int ssi_opt_longopts(struct option *buf, size_t cap, const struct option *extra)
{
    size_t n = 0;
    int i;

    if (cap < SSI_OPT_MODEL_COUNT + 1)
        return -1;
    buf[n].name = "variant";
    buf[n].has_arg = required_argument;
    buf[n].flag = NULL;
    buf[n].val = OPT_VARIANT;
    ++n;
    for (i = 0; i < SSI_IN_COUNT; ++i, ++n) {
        buf[n].name = model_inputs[i].name;
        buf[n].has_arg = required_argument;
        buf[n].flag = NULL;
        buf[n].val = OPT_INPUT(i);
    }
    for (; extra != NULL && extra->name != NULL; ++extra, ++n) {
        if (n + 1 >= cap)
            return -1;
        buf[n] = *extra;
    }
    memset(&buf[n], 0, sizeof buf[n]);
    return (int)n;
}

int ssi_opt_model(int code, const char *arg, ssi_cli_model *mo)
{
    if (code == OPT_VARIANT) {
        const ssi_model *m = find_model(arg);
        if (m == NULL) {
            fprintf(stderr, "ssi: --variant: invalid value '%s': expected one of ",
                    arg);
            print_model_names(stderr);
            fputs(" (or a declared model, `ssi models`, where the command takes --model)\n",
                  stderr);
            return -1;
        }
        mo->model = m;
        return 1;
    }
    if (code >= OPT_INPUT(0) && code < OPT_INPUT(SSI_IN_COUNT)) {
        /* Parsed in ssi_opt_model_finish, once omega-theta is known. */
        mo->arg[code - OPT_INPUT(0)] = arg;
        return 1;
    }
    return 0;
}

/* Range of input id for messages; ebar's upper end is omega-theta. */
static void input_range_text(const ssi_cli_model *mo, int id, int ot_known,
                             char *buf, size_t len)
{
    double lo = 0.0, hi = INFINITY;
    int lo_closed = 0, hi_closed = 0;

    (void)ssi_input_range(id, &lo, &lo_closed, &hi, &hi_closed);
    if (id == SSI_IN_EBAR) {
        hi = ot_known ? mo->in.omega_theta : (double)NAN;
        hi_closed = 0;
        format_range(buf, len, lo, lo_closed, hi, hi_closed,
                     model_inputs[SSI_IN_OMEGA_THETA].name);
    } else {
        format_range(buf, len, lo, lo_closed, hi, hi_closed, NULL);
    }
}

int ssi_opt_model_finish(ssi_cli_model *mo)
{
    int i, st, bad = -1, first_bad = -1, ot_known = 1;
    char range[160], shown[40];

    if (mo->model == NULL) {
        ssi_opt_error("no model variants are registered");
        return -1;
    }
    /* Parse everything first so that an ebar message can quote the final
     * omega-theta, then report the first failure in table order. */
    for (i = 0; i < SSI_IN_COUNT; ++i) {
        if (mo->arg[i] == NULL)
            continue;
        if (parse_double(mo->arg[i], input_field(&mo->in, i)) != 0) {
            if (first_bad < 0)
                first_bad = i;
            if (i == SSI_IN_OMEGA_THETA)
                ot_known = 0;
        }
    }
    /* A bad ebar next to a bad omega-theta is a consequence: blame the cause. */
    if (first_bad == SSI_IN_EBAR && !ot_known)
        first_bad = SSI_IN_OMEGA_THETA;
    if (first_bad >= 0) {
        input_range_text(mo, first_bad, ot_known, range, sizeof range);
        invalid_value(model_inputs[first_bad].name, mo->arg[first_bad], "",
                      range);
        return -1;
    }

    if (ssi_inputs_validate(&mo->in, &bad) != SSI_SUCCESS) {
        if (bad < 0 || bad >= SSI_IN_COUNT) {
            ssi_opt_error("invalid model inputs: %s",
                          ssi_strerror(SSI_EBADPARAM));
            return -1;
        }
        input_range_text(mo, bad, 1, range, sizeof range);
        if (mo->arg[bad] != NULL) {
            invalid_value(model_inputs[bad].name, mo->arg[bad], "", range);
        } else {
            /* A default can be invalidated by another option (ebar by a
             * small --omega-theta); say it was the default. */
            ssi_opt_format_double(shown, sizeof shown,
                                  *input_field(&mo->in, bad));
            invalid_value(model_inputs[bad].name, shown, " (default)", range);
        }
        return -1;
    }

    st = ssi_constants(mo->model, &mo->in, mo->p);
    if (st != SSI_SUCCESS) {
        constants_error(mo, st);
        return -1;
    }
    return 0;
}

/* The finite limits of input id at the other defaults, where they are
 * narrower than its range (constants_limit). */
static void usage_limits(FILE *fp, const ssi_model *m, const ssi_inputs *def,
                         int id)
{
    ssi_inputs t = *def;
    double lo, hi, lim[2], x = *input_field(&t, id);
    int lo_closed, hi_closed;
    char l[40], h[40];

    if (m == NULL ||
        ssi_input_range(id, &lo, &lo_closed, &hi, &hi_closed) == NULL)
        return;
    /* toward the extreme representable values inside the range */
    lim[0] = constants_limit(m, def, id, x,
                             lo_closed ? lo : nextafter(lo, HUGE_VAL));
    lim[1] = constants_limit(m, def, id, x,
                             hi_closed ? hi : nextafter(hi, -HUGE_VAL));
    if (isnan(lim[0]) && isnan(lim[1]))
        return;
    if (isnan(lim[0]))
        snprintf(l, sizeof l, "%s", "any");
    else
        ssi_opt_format_double(l, sizeof l, lim[0]);
    if (isnan(lim[1]))
        snprintf(h, sizeof h, "%s", "any");
    else
        ssi_opt_format_double(h, sizeof h, lim[1]);
    fprintf(fp, "  %-27s   finite model constants (others at defaults): "
            "[%s, %s]\n", "", l, h);
}

void ssi_opt_model_usage(FILE *fp)
{
    ssi_inputs def;
    const ssi_model *dm;
    char range[160], shown[40];
    int i;
    ssi_cli_model tmp;

    ssi_inputs_default(&def);
    ssi_opt_model_init(&tmp);
    dm = tmp.model;
    fputs("Model options (Table 1 of the paper; nondimensional):\n", fp);
    fputs("  --variant NAME              model variant: ", fp);
    print_model_names(fp);
    fprintf(fp, " (default %s)\n", dm != NULL ? dm->name : "none");
    for (i = 0; i < ssi_model_count; ++i)
        if (ssi_models[i] != NULL)
            fprintf(fp, "      %-10s %s\n", ssi_models[i]->name,
                    ssi_models[i]->description != NULL
                        ? ssi_models[i]->description : "");
    for (i = 0; i < SSI_IN_COUNT; ++i) {
        char flag[40];

        input_range_text(&tmp, i, 0, range, sizeof range);
        ssi_opt_format_double(shown, sizeof shown, *input_field(&def, i));
        snprintf(flag, sizeof flag, "--%s X", model_inputs[i].name);
        fprintf(fp, "  %-27s %s\n  %-27s   default %s, range %s\n", flag,
                model_inputs[i].help, "", shown, range);
        usage_limits(fp, dm, &def, i);
    }
}

/* How many long options start with the prefix in word ("--om" -> 2). */
static int prefix_matches(const char *word, const struct option *longopts)
{
    size_t len;
    int n = 0;

    if (strncmp(word, "--", 2) != 0 || longopts == NULL)
        return 0;
    word += 2;
    len = strcspn(word, "=");
    for (; longopts->name != NULL; ++longopts) {
        if (len == 0 || strncmp(longopts->name, word, len) != 0)
            continue;
        if (longopts->name[len] == '\0')
            return 1; /* an exact match is never ambiguous */
        ++n;
    }
    return n;
}

int ssi_opt_bad_getopt(const char *cmd, int code, char *const argv[],
                       const struct option *longopts)
{
    /* opterr is 0 so getopt_long stays quiet and this is the only line;
     * argv[optind - 1] is the offending word of a long option (optopt is
     * 0 for an unknown one), optopt the letter of a short one. */
    const char *word = (optind > 0) ? argv[optind - 1] : "";

    int is_long = strncmp(word, "--", 2) == 0;
    int matches = is_long ? prefix_matches(word, longopts) : 0;

    if (code == ':' && is_long)
        ssi_opt_error("%s: option '%s' requires an argument", cmd, word);
    else if (code == ':')
        ssi_opt_error("%s: option '-%c' requires an argument", cmd, optopt);
    else if (!is_long)
        ssi_opt_error("%s: unknown option '-%c'", cmd,
                      optopt != 0 ? optopt : '?');
    else if (matches > 1)
        ssi_opt_error("%s: ambiguous option '%s'", cmd, word);
    else if (matches == 1)
        /* known but given "=value" although it takes none (--help=1) */
        ssi_opt_error("%s: option '%s' takes no argument", cmd, word);
    else
        ssi_opt_error("%s: unknown option '%s'", cmd, word);
    return SSI_EXIT_USAGE;
}
