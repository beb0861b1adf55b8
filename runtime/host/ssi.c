/*
 * ssi host: the `ssi` command.  Dispatches subcommands: sigma and solve
 * (one frequency, CSV on stdout) here, the rest from commands.h.
 * Diagnostics are single lines on stderr and the exit status says why.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "declared_cli.h"
#include "hb_point.h"
#include "ssi_declared.h"
#include "options.h"
#include "output.h"

#ifndef SSI_VERSION
#define SSI_VERSION "0.1.0"
#endif

/* Continuation schedule of `ssi solve` (see solve_continuation). */
#define SOLVE_OMEGA_START 0.05
#define SOLVE_MAX_STEP 0.005
#define SOLVE_MAX_HALVINGS 20
#define SOLVE_FTOL 1e-10
#define SOLVE_MAX_ITER 50
/* Steps beyond this mean an absurd --omega, not a hard problem: refuse
 * rather than run for hours (omega ~ 5e5 at 0.005 per step). */
#define SOLVE_MAX_STEPS 1e8

enum { OPT_OMEGA = SSI_OPT_USER, OPT_HELP = 'h' };

/* A subcommand is either local (run, which gets its table entry for
 * names and usage) or lives in its own file (ext, see commands.h). */
typedef struct subcommand {
    const char *name;
    const char *summary;
    int (*run)(const struct subcommand *sc, int argc, char **argv);
    int (*ext)(int argc, char **argv);
} subcommand;

static int cmd_sigma(const subcommand *sc, int argc, char **argv);
static int cmd_models(int argc, char **argv);
static int cmd_solve(const subcommand *sc, int argc, char **argv);

/* Feature modules define SSI_HAVE_CMD_<NAME> when they add their source, so
 * the command list always matches what was linked. */
static const subcommand subcommands[] = {
    {"sigma", "foundation-interaction coefficients sigma1..4 at one omega",
     cmd_sigma, NULL},
    {"solve", "steady-state amplitudes and phases at one omega", cmd_solve,
     NULL},
    {"models", "the declared models (derive/models/): inputs, defaults, ranges, outputs", NULL,
     cmd_models},
#ifdef SSI_HAVE_CMD_SPECTRUM
    {"spectrum", "response spectrum over a frequency range (continuation)",
     NULL, ssi_cmd_spectrum},
#endif
#ifdef SSI_HAVE_CMD_PEAK
    {"peak", "peak ductility of both elements (mu1, mu2), optionally vs one parameter", NULL,
     ssi_cmd_peak},
#endif
#ifdef SSI_HAVE_CMD_FIGURES
    {"figures", "the paper's Figures 4-8 (+ G_a, alpha effects) as PNG/SVG/CSV + index.html", NULL, ssi_cmd_figures},
#endif
#ifdef SSI_HAVE_CMD_FINDINGS
    {"findings", "the paper's findings as executable checks (holds / does not hold)", NULL, ssi_cmd_findings},
#endif
#ifdef SSI_HAVE_CMD_VERIFY
    {"verify", "KB solution against time integration of eqs. (1)-(5)", NULL,
     ssi_cmd_verify},
#endif
#ifdef SSI_HAVE_CMD_STUDY
    {"study", "parameter grid over any model option (OpenMP, shardable)", NULL, ssi_cmd_study},
#endif
};
#define N_SUBCOMMANDS (sizeof subcommands / sizeof subcommands[0])

static void usage_main(FILE *fp)
{
    size_t i;

    fputs("Usage: ssi <command> [options]\n"
          "       ssi --help | --version\n"
          "Steady-state response of a bilinear asymmetric building on a "
          "flexible foundation.\n\nCommands:\n", fp);
    for (i = 0; i < N_SUBCOMMANDS; ++i)
        fprintf(fp, "  %-8s %s\n", subcommands[i].name, subcommands[i].summary);
    fputs("\nRun 'ssi <command> --help' for a command's options.\n"
          "Exit status: 0 success, 2 bad input, 3 no convergence.\n", fp);
}

static void usage_omega_cmd(const subcommand *sc, FILE *fp)
{
    fprintf(fp, "Usage: ssi %s --omega W%s [model options]\n%s.\n\n", sc->name,
            strcmp(sc->name, "solve") == 0 ? " [--harmonics H [--odd] [--harmonics-out FILE]]" : "",
            sc->summary);
    fputs("Options:\n"
          "  --omega W                   frequency ratio w/w_x, in (0, inf); "
          "required\n", fp);
    if (strcmp(sc->name, "solve") == 0)
        fputs("  --harmonics H               harmonic balance with harmonics 0..H of the\n"
              "                              variant's declared model, from its KB solution:\n"
              "                              first harmonics, true peaks, means, truncation\n"
              "                              indicators, Floquet verdict (columns in\n"
              "                              docs/harmonic-balance.md, \"Commands\"); integer\n"
              "                              in [1, " SSI_HB_H_MAX_S "], 1 = KB\n"
              "  --odd                       with --harmonics: odd harmonics only\n"
              "  --harmonics-out FILE        with --harmonics: the harmonic content as CSV\n",
              fp);
    fputs("  -h, --help                  print this help and exit\n", fp);
    ssi_opt_model_usage(fp);
}

/* Exit status after writing results: stdout errors must not pass as
 * success (e.g. a full disk under a redirect). */
static int finish_output(int status)
{
    return ssi_stdout_finish("ssi", status);
}

/*
 * Parse `--omega W [model options]` for sc.  Returns -1 when the caller
 * should go on, otherwise the exit status (0 after --help).
 */
static int parse_omega_args(const subcommand *sc, int argc, char **argv,
                            ssi_cli_model *mo, double *omega,
                            const char **omega_arg)
{
    static const struct option extra[] = {
        {"omega", required_argument, NULL, OPT_OMEGA},
        {"help", no_argument, NULL, OPT_HELP},
        {NULL, 0, NULL, 0}
    };
    struct option longopts[SSI_OPT_MODEL_COUNT + 3];
    int c, have_omega = 0;

    if (ssi_opt_longopts(longopts, sizeof longopts / sizeof longopts[0],
                         extra) < 0) {
        ssi_opt_error("%s: internal error: option table too small", sc->name);
        return SSI_EXIT_FAILURE;
    }
    ssi_opt_model_init(mo);
    opterr = 0;
    optind = 1;
    while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        switch (c) {
        case OPT_HELP:
            usage_omega_cmd(sc, stdout);
            return finish_output(SSI_EXIT_OK);
        case OPT_OMEGA:
            if (ssi_opt_number("omega", optarg, 0.0, 0, INFINITY, 0,
                               omega) != 0)
                return SSI_EXIT_USAGE;
            *omega_arg = optarg;
            have_omega = 1;
            break;
        case '?':
        case ':':
            return ssi_opt_bad_getopt(sc->name, c, argv, longopts);
        default:
            switch (ssi_opt_model(c, optarg, mo)) {
            case 1:
                break;
            case 0: /* a code in longopts that nobody handles: a bug here */
                ssi_opt_error("%s: internal error: unhandled option code %d",
                              sc->name, c);
                return SSI_EXIT_FAILURE;
            default:
                return SSI_EXIT_USAGE;
            }
            break;
        }
    }
    if (optind < argc) {
        ssi_opt_error("%s: unexpected argument '%s'", sc->name, argv[optind]);
        return SSI_EXIT_USAGE;
    }
    if (ssi_opt_model_finish(mo) != 0)
        return SSI_EXIT_USAGE;
    if (!have_omega) {
        ssi_opt_error("%s: missing required option --omega", sc->name);
        return SSI_EXIT_USAGE;
    }
    return -1;
}

/* A CSV number: the shortest text that reads back to the same double
 * (never more digits than %.17g), so output round-trips without noise
 * like 0.80000000000000004. */
static void put_number(double x)
{
    char buf[40];

    ssi_opt_format_double(buf, sizeof buf, x);
    fputs(buf, stdout);
}

/* One CSV field: the value, or nothing if it is not finite (never "nan"). */
static void put_field(double x)
{
    fputc(',', stdout);
    if (isfinite(x))
        put_number(x);
}

static int cmd_models(int argc, char **argv)
{
    return finish_output(ssi_dm_cmd_models(argc, argv));
}

static int cmd_sigma(const subcommand *sc, int argc, char **argv)
{
    ssi_cli_model mo;
    double omega = 0.0;
    const char *omega_arg = NULL;
    ssi_real sigma[4];
    const char *declared = ssi_dm_cli_model_arg(argc, argv);
    int i, ok = 1, rc;

    if (declared != NULL)
        return finish_output(ssi_dm_cmd_sigma(declared, argc, argv));
    rc = parse_omega_args(sc, argc, argv, &mo, &omega, &omega_arg);
    if (rc >= 0)
        return rc;
    if (mo.model->sigma == NULL || mo.model->nsigma != 4) {
        ssi_opt_error("--variant: '%s' has no foundation coefficients sigma",
                      mo.model->name);
        return SSI_EXIT_USAGE;
    }
    mo.model->sigma((ssi_real)omega, mo.p, sigma, NULL);

    puts("omega,sigma1,sigma2,sigma3,sigma4");
    put_number(omega);
    for (i = 0; i < 4; ++i) {
        put_field((double)sigma[i]);
        ok = ok && isfinite((double)sigma[i]);
    }
    putchar('\n');
    if (!ok) {
        ssi_opt_error("sigma: non-finite sigma at omega=%.10g", omega);
        return finish_output(SSI_EXIT_NOCONV);
    }
    return finish_output(SSI_EXIT_OK);
}

static int all_finite(const ssi_real *v, int n)
{
    int i;

    for (i = 0; i < n; ++i)
        if (!isfinite((double)v[i]))
            return 0;
    return 1;
}

/*
 * Natural-parameter continuation of the production unknowns z from
 * omega0 = min(0.05, omega) up to omega.  The bilinear response is
 * multivalued near resonance, so a cold Newton start at omega can land on
 * either branch or none; following the branch up from the quasi-static end,
 * where the linear guess is close, picks the branch a slow upward sweep
 * would.  Grid steps are even and at most SOLVE_MAX_STEP; a failed step is
 * halved (up to SOLVE_MAX_HALVINGS times per grid step) and the grid point
 * is then reached with the smaller step.  On failure returns the last
 * Newton status and *reached is the last omega solved (NAN if none).
 */
int ssi_solve_continuation(const ssi_model *m, const ssi_real *p,
                           double omega, ssi_real *z, double *reached,
                           int *halvings_out)
{
    const double omega0 = omega < SOLVE_OMEGA_START ? omega : SOLVE_OMEGA_START;
    double nsteps, k, grid, cur, target, h, next;
    ssi_real trial[SSI_NZ_MAX];
    int st, halvings;
    const size_t zbytes = (size_t)m->nz * sizeof z[0];

    *reached = NAN;
    *halvings_out = 0;
    if (m->nz <= 0 || m->nz > SSI_NZ_MAX)
        return SSI_EBADMODEL;
    /* Building variants: the alpha = 1 solution; any other model: the
     * elastic solution, one Newton step from z = 0 where no element yields
     * (the two coincide). */
    st = ssi_model_is_builtin(m) ? ssi_linear_guess(m, p, (ssi_real)omega0, z)
                         : ssi_elastic_guess(m, p, (ssi_real)omega0, z);
    if (st != SSI_SUCCESS)
        return st;
    st = ssi_newton_solve(m, p, (ssi_real)omega0, z, (ssi_real)SOLVE_FTOL,
                          SOLVE_MAX_ITER, NULL);
    if (st == SSI_SUCCESS && !all_finite(z, m->nz))
        st = SSI_ENONFINITE;
    if (st != SSI_SUCCESS)
        return st;
    cur = omega0;
    *reached = cur;

    /* The slack keeps (0.8 - 0.05)/0.005 = 150.0000000001 at 150 steps. */
    nsteps = ceil((omega - omega0) / SOLVE_MAX_STEP * (1.0 - 1e-12));
    grid = nsteps > 0 ? (omega - omega0) / nsteps : 0.0;
    for (k = 1; k <= nsteps; k += 1) {
        /* The last grid point is omega itself, not omega0 + n*grid. */
        target = (k == nsteps) ? omega : omega0 + k * grid;
        h = grid;
        halvings = 0;
        while (cur < target) {
            /* The slack absorbs rounding in omega0 + k*grid, which would
             * otherwise leave a sliver step of ~1e-18 before the target. */
            next = (target - cur <= h * (1.0 + 1e-9)) ? target : cur + h;
            memcpy(trial, z, zbytes);
            st = ssi_newton_solve(m, p, (ssi_real)next, trial,
                                  (ssi_real)SOLVE_FTOL, SOLVE_MAX_ITER, NULL);
            if (st == SSI_SUCCESS && !all_finite(trial, m->nz))
                st = SSI_ENONFINITE;
            if (st == SSI_SUCCESS) {
                memcpy(z, trial, zbytes);
                cur = next;
                *reached = cur;
                continue;
            }
            if (halvings == SOLVE_MAX_HALVINGS) {
                *halvings_out = halvings;
                return st;
            }
            ++halvings;
            h *= 0.5;
        }
    }
    return SSI_SUCCESS;
}

/* `ssi solve --variant V --harmonics H ...`: harmonic balance is a
 * computation on the declared model (derive/models/V.model, the same
 * equations and inputs as the built-in variant), so the command goes to
 * `ssi solve --model V` with --variant taken out.  Returns -1 when argv has
 * no harmonic-balance option. */
static int solve_variant_hb(int argc, char **argv)
{
    char *args[256];
    const char *variant = "paper";
    int i, n = 0, hb = 0;

    if (argc > 250)
        return -1;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--") == 0)
            break;
        if (strcmp(argv[i], "--harmonics") == 0 || strncmp(argv[i], "--harmonics=", 12) == 0 ||
            strcmp(argv[i], "--odd") == 0 || strcmp(argv[i], "--harmonics-out") == 0 ||
            strncmp(argv[i], "--harmonics-out=", 16) == 0)
            hb = 1;
    }
    if (!hb)
        return -1;
    args[n++] = argv[0];
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--variant") == 0 && i + 1 < argc) {
            variant = argv[++i];
            continue;
        }
        if (strncmp(argv[i], "--variant=", 10) == 0) {
            variant = argv[i] + 10;
            continue;
        }
        args[n++] = argv[i];
    }
    args[n] = NULL;
    if (ssi_dm_find(variant) == NULL) {
        ssi_opt_error("--variant: invalid value '%s' with --harmonics: harmonic balance "
                      "needs the declared model of that name (ssi solve --model NAME)", variant);
        return SSI_EXIT_USAGE;
    }
    return ssi_dm_cmd_solve(variant, n, args);
}

static int cmd_solve(const subcommand *sc, int argc, char **argv)
{
    ssi_cli_model mo;
    const char *declared = ssi_dm_cli_model_arg(argc, argv);
    double omega = 0.0, reached, nsteps;
    const char *omega_arg = NULL;
    ssi_real z[SSI_NZ_MAX], out[6];
    int i, st, rc, halvings;

    if (declared != NULL)
        return finish_output(ssi_dm_cmd_solve(declared, argc, argv));
    rc = solve_variant_hb(argc, argv);
    if (rc >= 0)
        return finish_output(rc);
    rc = parse_omega_args(sc, argc, argv, &mo, &omega, &omega_arg);
    if (rc >= 0)
        return rc;
    nsteps = (omega - SOLVE_OMEGA_START) / SOLVE_MAX_STEP;
    if (nsteps > SOLVE_MAX_STEPS) {
        ssi_opt_error("--omega: invalid value '%s': continuation from "
                      "%g in steps of %g would take more than %.0f steps",
                      omega_arg, SOLVE_OMEGA_START, SOLVE_MAX_STEP,
                      SOLVE_MAX_STEPS);
        return SSI_EXIT_USAGE;
    }
    if (mo.model->nz != 4) {
        /* ssi_response reads the four building unknowns (eqs. 21-23). */
        ssi_opt_error("--variant: '%s' is not a building model (nz=%d)",
                      mo.model->name, mo.model->nz);
        return SSI_EXIT_USAGE;
    }

    st = ssi_solve_continuation(mo.model, mo.p, omega, z, &reached, &halvings);
    if (st == SSI_SUCCESS) {
        ssi_response(mo.model, mo.p, z, out);
        if (!all_finite(out, 6))
            st = SSI_ENONFINITE;
    }

    puts("omega,A1,phi1,A2,phi2,A3,A4,status");
    put_number(omega);
    for (i = 0; i < 6; ++i)
        /* A failed solve has no values at omega: leave the fields empty
         * rather than print an iterate that is not a solution. */
        put_field(st == SSI_SUCCESS ? (double)out[i] : (double)NAN);
    printf(",%s\n", ssi_status_name(st));
    if (st == SSI_SUCCESS)
        return finish_output(SSI_EXIT_OK);

    if (isnan(reached))
        ssi_opt_error("solve: %s at omega=%.10g: %s", ssi_status_name(st),
                      omega < SOLVE_OMEGA_START ? omega : SOLVE_OMEGA_START,
                      ssi_strerror(st));
    else if (halvings > 0)
        ssi_opt_error("solve: %s: continuation stalled at omega=%.10g after "
                      "%d step halvings: %s", ssi_status_name(st), reached,
                      halvings, ssi_strerror(st));
    else
        ssi_opt_error("solve: %s at omega=%.10g: %s", ssi_status_name(st), omega,
                      ssi_strerror(st));
    return finish_output(SSI_EXIT_NOCONV);
}

int main(int argc, char **argv)
{
    size_t i;
    const char *cmd;

    if (argc < 2) {
        ssi_opt_error("missing command (try 'ssi --help')");
        return SSI_EXIT_USAGE;
    }
    cmd = argv[1];
    if (strcmp(cmd, "--version") == 0) {
        puts("ssi " SSI_VERSION);
        return finish_output(SSI_EXIT_OK);
    }
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 ||
        strcmp(cmd, "help") == 0) {
        usage_main(stdout);
        return finish_output(SSI_EXIT_OK);
    }
    for (i = 0; i < N_SUBCOMMANDS; ++i)
        if (strcmp(cmd, subcommands[i].name) == 0) {
            /* argv[1] becomes argv[0] so getopt_long sees the options. */
            if (subcommands[i].run != NULL)
                return subcommands[i].run(&subcommands[i], argc - 1, argv + 1);
            return subcommands[i].ext(argc - 1, argv + 1);
        }
    if (cmd[0] == '-')
        ssi_opt_error("unknown option '%s' (try 'ssi --help')", cmd);
    else
        ssi_opt_error("unknown command '%s' (try 'ssi --help')", cmd);
    return SSI_EXIT_USAGE;
}
