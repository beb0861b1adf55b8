/*
 * ssi-bench: the report (bench.h): the table, the JSON (the setup, the
 * machine, every contender and the harmonic-balance block) and the CSV of
 * ssi-newton's solutions in `ssi solve`'s columns.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "bench.h"
#include "output.h"

static void json_number(FILE *fp, double x)
{
    char buf[40];

    if (!isfinite(x)) {
        fputs("null", fp);
        return;
    }
    ssi_opt_format_double(buf, sizeof buf, x);
    fputs(buf, fp);
}

void bench_read_machine(run_info *ri)
{
    FILE *fp = fopen("/proc/cpuinfo", "r");
    char line[512];

    snprintf(ri->cpu, sizeof ri->cpu, "unknown");
    while (fp != NULL && fgets(line, sizeof line, fp) != NULL) {
        char *colon = strchr(line, ':');
        if (strncmp(line, "model name", 10) == 0 && colon != NULL) {
            size_t len;
            colon += 1 + strspn(colon + 1, " \t");
            len = strcspn(colon, "\n");
            snprintf(ri->cpu, sizeof ri->cpu, "%.*s", (int)len, colon);
            break;
        }
    }
    if (fp != NULL)
        fclose(fp);
    ri->cores = sysconf(_SC_NPROCESSORS_ONLN);
    ri->load[0] = ri->load[1] = ri->load[2] = NAN;
    fp = fopen("/proc/loadavg", "r");
    if (fp != NULL) {
        if (fscanf(fp, "%lf %lf %lf", &ri->load[0], &ri->load[1],
                   &ri->load[2]) != 3)
            ri->load[0] = ri->load[1] = ri->load[2] = NAN;
        fclose(fp);
    }
}

/* A JSON string of plain text (the CPU name): quotes and controls dropped. */
static void json_text(FILE *fp, const char *t)
{
    fputc('"', fp);
    for (; *t != '\0'; ++t)
        if (*t != '"' && *t != '\\' && (unsigned char)*t >= 0x20)
            fputc(*t, fp);
    fputc('"', fp);
}

/* The input called name: of the declared model, or of the variant; NAN
 * where the model has none. */
static double input_value(const run_info *ri, const char *name)
{
    int k;

    if (ri->dm != NULL) {
        k = ssi_dm_input_index(ri->dm, name);
        return k >= 0 ? ri->din[k] : NAN;
    }
    for (k = 0; k < SSI_IN_COUNT; ++k)
        if (strcmp(ssi_opt_input_name(k), name) == 0)
            return ssi_opt_input_value(&ri->mo->in, k);
    return NAN;
}

void bench_print_json(const bench *b, const contender_stats *cs,
                       const derive_info *di, const ops_info *oi,
                       const run_info *ri, const ssi_bench_hb *hb)
{
    int c;

    printf("{\"points\": %ld,\n \"setup\": {\"sigma_once_per_point\": %s, "
           "\"starts\": \"%s\", \"tolerance\": ", b->npts,
           b->have_sg ? "true" : "false", bench_start_names[b->order]);
    json_number(stdout, BENCH_FTOL);
    printf(", \"max_iter\": %d, \"repeats\": %d, \"statistic\": \"median\", "
           "\"clock\": \"%s\", \"model\": \"%s\", \"omega_min\": ",
           BENCH_MAX_ITER, ri->repeats,
           bench_wall_clock() ? "wall" : "cpu", b->m->name);
    json_number(stdout, ri->omin);
    fputs(", \"omega_max\": ", stdout);
    json_number(stdout, ri->omax);
    fputs(", \"chi\": ", stdout);
    json_number(stdout, input_value(ri, "chi"));
    fputs(", \"alpha\": ", stdout);
    json_number(stdout, input_value(ri, "alpha"));
    fputs(", \"ga\": ", stdout);
    json_number(stdout, input_value(ri, "ga"));
    if (ri->dm != NULL) {
        /* every input of the declared model, by its option name */
        fputs(", \"inputs\": {", stdout);
        for (c = 0; c < ri->dm->n_in; ++c) {
            printf("%s\"%s\": ", c ? ", " : "", ri->dm->inputs[c].name);
            json_number(stdout, ri->din[c]);
        }
        fputc('}', stdout);
    }
    fputs("},\n \"machine\": {\"cpu\": ", stdout);
    json_text(stdout, ri->cpu);
    printf(", \"cores\": %ld, \"load_average\": [", ri->cores);
    for (c = 0; c < 3; ++c) {
        if (c)
            fputs(", ", stdout);
        json_number(stdout, ri->load[c]);
    }
    fputs("]},\n \"contenders\": [", stdout);
    for (c = 0; c < C_COUNT; ++c) {
        printf("%s{\"name\": \"%s\", \"us_per_point\": ", c ? ",\n   " : "",
               bench_contender_names[c]);
        if (cs[c].available) {
            json_number(stdout, cs[c].us_per_point);
            fputs(", \"us_per_point_min\": ", stdout);
            json_number(stdout, cs[c].us_min);
            fputs(", \"us_per_point_max\": ", stdout);
            json_number(stdout, cs[c].us_max);
            fputs(", \"iterations_per_point\": ", stdout);
            json_number(stdout, cs[c].iters_per_point);
            fputs(", \"evaluations_per_point\": ", stdout);
            json_number(stdout, cs[c].fev_per_point);
            printf(", \"failures\": %ld}", cs[c].failures);
        } else {
            /* Missing contender: nulls, never made-up numbers. */
            fputs("null, \"us_per_point_min\": null, \"us_per_point_max\": "
                  "null, \"iterations_per_point\": null, "
                  "\"evaluations_per_point\": null, \"failures\": null}",
                  stdout);
        }
    }
    fputs("],\n \"derive_seconds\": ", stdout);
    if (di->ran == 1)
        json_number(stdout, di->wall);
    else
        fputs("null", stdout);
    fputs(",\n \"ops\": {\"with_cse\": ", stdout);
    if (oi->ok)
        printf("%ld, \"without_cse\": %ld}", oi->with_cse, oi->without_cse);
    else
        fputs("null, \"without_cse\": null}", stdout);
    ssi_bench_hb_json(stdout, hb);
    fputs("}\n", stdout);
}

/* A table cell: the number, or "-" where it was not measured. */
static void cell(double x, int width, const char *fmt)
{
    if (isfinite(x))
        printf(fmt, width, x);
    else
        printf("%*s", width, "-");
}

void bench_print_table(const bench *b, const contender_stats *cs,
                        const derive_info *di, const ops_info *oi,
                        const run_info *ri)
{
    int c;
    const double base = cs[C_SSI_NEWTON].us_per_point;
    const int repeats = ri->repeats;
    const double omin = ri->omin, omax = ri->omax;

    printf("ssi-bench: model %s, %ld points, Omega in [%g, %g], tolerance "
           "max|F| <= %g, median of %d repeats, %s clock\n", b->m->name,
           b->npts, omin, omax, BENCH_FTOL, repeats,
           bench_wall_clock() ? "wall" : "thread CPU");
    if (ri->dm != NULL) {
        fputs("inputs:", stdout);
        for (c = 0; c < ri->dm->n_in; ++c)
            printf(" --%s %g", ri->dm->inputs[c].name, ri->din[c]);
        putchar('\n');
    }
    printf("setup: sigma once per point for every contender: %s; starts: %s\n\n",
           b->have_sg ? "yes"
           : b->m->residual_sg == NULL ? "no (model has no residual_sg)"
                                       : "no (more coefficients than SSI_NSIGMA_MAX)",
           bench_start_help[b->order]);
    printf("machine: %s, %ld cores, load average at start %.2f %.2f %.2f\n\n",
           ri->cpu, ri->cores, ri->load[0], ri->load[1], ri->load[2]);
    printf("%-17s %8s %10s %8s %8s %7s %7s %8s %9s %17s  %s\n", "contender",
           "points", "us/point", "x(a)", "iter/pt", "F/pt", "J/pt",
           "failures", "max|dz|", "us/pt min..max", "solver");
    for (c = 0; c < C_COUNT; ++c) {
        if (!cs[c].available) {
            printf("%-17s %8s %10s %8s %8s %7s %7s %8s %9s %17s  %s (%s)\n",
                   bench_contender_names[c], "-", "-", "-", "-", "-", "-", "-", "-",
                   "-",
                   bench_contender_help[c], cs[c].skipped ? "not run: --only"
                   : "missing: runtime/core/ssi_continuation.h not built in");
            continue;
        }
        printf("%-17s %8ld", bench_contender_names[c], cs[c].points);
        cell(cs[c].us_per_point, 11, "%*.4f");
        cell(cs[c].us_per_point / base, 9, "%*.2f");
        cell(cs[c].iters_per_point, 9, "%*.3f");
        cell(cs[c].fev_per_point, 8, "%*.3f");
        cell(cs[c].jev_per_point, 8, "%*.3f");
        printf(" %8ld", cs[c].failures);
        cell(cs[c].max_dev, 10, "%*.2e");
        printf(" %8.4f..%-7.4f  %s\n", cs[c].us_min, cs[c].us_max,
               bench_contender_help[c]);
    }
    printf("\nx(a): time per converged point over ssi-newton's, same run; "
           "F/pt, J/pt: residual and Jacobian\nevaluations per point (GSL's "
           "finite differences count as F); max|dz|: largest deviation\n"
           "from the reference path; min..max: spread of us/point over the "
           "repeats.  ssi-continuation\nsolves its own points (Omega step <= "
           "grid spacing, tangent and stability at each), from\nthe same "
           "first start.\n\n");
    if (di->ran == 1 && di->model)
        printf("ssi-derive --model: %.3f s wall (median of runs; derivation, CSE "
               "and emission %.3f s)\n", di->wall, di->derivation);
    else if (di->ran == 1)
        printf("ssi-derive: %.3f s wall (median of runs; derivation %.3f s, "
               "CSE + emission %.3f s, audit %.3f s)\n", di->wall,
               di->derivation, di->emission, di->audit);
    else if (di->ran == 0)
        printf("ssi-derive: not timed (%s)\n", di->why);
    else
        printf("ssi-derive: not timed: %s\n", di->why);
    if (oi->ok)
        printf("operations: %ld without CSE -> %ld with CSE (%.2fx fewer; "
               "banner of %s)\n", oi->without_cse, oi->with_cse,
               (double)oi->without_cse / (double)oi->with_cse, oi->path);
    else
        printf("operations: no count found in %s\n", oi->path);
}


static void csv_number(FILE *fp, double x)
{
    char buf[40];

    ssi_opt_format_double(buf, sizeof buf, x);
    fputs(buf, fp);
}

int bench_write_solutions(const char *path, const bench *b, const run_info *ri,
                          const double *sol)
{
    ssi_real z[SSI_NZ_MAX], out[SSI_DM_NOUT_MAX > 6 ? SSI_DM_NOUT_MAX : 6];
    const int nout = ri->dm != NULL ? ri->dm->nout : 6;
    ssi_out o;
    long i;
    int k;

    if (ri->dm == NULL && b->n != 4) {
        ssi_opt_error("--solutions: variant %s has no A1..A4 outputs", b->m->name);
        return -1;
    }
    if (ssi_out_open(&o, path) != 0)
        return -1;
    fputs("omega", o.fp);
    if (ri->dm != NULL)
        for (k = 0; k < nout; ++k)
            fprintf(o.fp, ",%s", ri->dm->outputs[k].name);
    else
        fputs(",A1,phi1,A2,phi2,A3,A4", o.fp);
    fputs(",status\n", o.fp);
    for (i = 0; i < b->npts; ++i) {
        const int ok = !isnan(sol[i * b->n]);

        csv_number(o.fp, b->omega[i]);
        if (ok) {
            for (k = 0; k < b->n; ++k)
                z[k] = (ssi_real)sol[i * b->n + k];
            if (ri->dm != NULL)
                ssi_dm_outputs(ri->dm, z, b->p, out);
            else
                ssi_response(b->m, b->p, z, out);
        }
        for (k = 0; k < nout; ++k) {
            fputc(',', o.fp);
            if (ok)
                csv_number(o.fp, (double)out[k]);
        }
        fprintf(o.fp, ",%s\n", ok ? ssi_status_name(SSI_SUCCESS) : "failed");
    }
    return ssi_out_commit(&o) == 0 ? 0 : -1;
}
