/*
 * ssi host: the command line of declared models (derive/models/).  With
 * --model NAME, a subcommand takes that model's own inputs as options,
 * named, defaulted and ranged by its model file.
 */
#ifndef SSI_DECLARED_CLI_H
#define SSI_DECLARED_CLI_H

#include <getopt.h>
#include <stdio.h>

#include "spectrum.h"
#include "ssi_declared.h"

/* The NAME of a --model NAME (or --model=NAME) in argv, else NULL. */
const char *ssi_dm_cli_model_arg(int argc, char **argv);

/* --variant stays an alias of --model: the NAME of a --variant NAME that
 * is a declared model but no built-in variant (those keep their own
 * path), else NULL. */
const char *ssi_dm_cli_variant_alias(int argc, char **argv);

/* `ssi solve --model NAME --omega W [--INPUT VALUE ...]`: the model's
 * named outputs at W, continued up from the quasi-static end.  Returns the
 * exit status (stdout is flushed by the caller).  (dm_solve.c) */
int ssi_dm_cmd_solve(const char *model, int argc, char **argv);

/* `ssi peak --model NAME [--omega-min A] [--omega-max B] [--INPUT V ...]`:
 * the peak ductility of every element over [A, B] (mu_e = max |delta_e|/
 * yield_e along the continuation curve, from the generated kinematics;
 * dm_solve.c). */
int ssi_dm_cmd_peak(const char *model, int argc, char **argv);

/* `ssi sigma --model NAME --omega W [--INPUT VALUE ...]`: omega, the model
 * file's sigma lines, the forcing G and the reduced dynamic stiffness H at
 * W (runtime/host/dm_sigma.c). */
int ssi_dm_cmd_sigma(const char *model, int argc, char **argv);

/* The model named name ('-' and '_' alike), or NULL after a one-line error
 * naming the valid ones (or saying it has more unknowns than this build). */
const ssi_dmodel *ssi_dm_cli_find(const char *name);

/* Input i's valid range as written in its model file, "[0, omega-theta)". */
void ssi_dm_cli_format_range(char *buf, size_t len, const ssi_dmodel *m, int i);

/* `ssi models [NAME]`: each declared model (or NAME) with its file, DOFs,
 * elements, inputs (default, range), outputs and sigma lines
 * (runtime/host/dm_models.c). */
int ssi_dm_cmd_models(int argc, char **argv);

/* ", "-separated names of the declared models. */
void ssi_dm_cli_model_names(FILE *fp);

/* A subcommand's own options besides the model's inputs, for
 * ssi_dm_cli_parse: codes from SSI_DM_OPT_EXTRA up (below 1000), at most
 * SSI_DM_EXTRA_MAX entries. */
#define SSI_DM_OPT_EXTRA 500
#define SSI_DM_EXTRA_MAX 16
typedef struct ssi_dm_extra {
    const struct option *opts;   /* terminated by an entry with NULL name  */
    /* One parsed option: 0, or an exit status after a one-line error. */
    int (*handle)(int code, const char *arg, void *ctx);
    void *ctx;
    /* The usage lines before "--model NAME" and the model options. */
    void (*usage)(const ssi_dmodel *m, FILE *fp);
} ssi_dm_extra;

/* Parse argv: --model, -h/--help, x's options and the model's inputs into
 * in[m->n_in] (defaults first; the whole set validated, a bad value gets
 * one line naming option, value and range).  Returns -1 to go on, else the
 * exit status (SSI_EXIT_OK after --help). */
int ssi_dm_cli_parse(const ssi_dmodel *m, const char *cmd, int argc, char **argv,
                     const ssi_dm_extra *x, double *in);

/* The same, and given[m->n_in] (nullable): each input's option text,
 * NULL where the default applies. */
int ssi_dm_cli_parse_given(const ssi_dmodel *m, const char *cmd, int argc, char **argv,
                           const ssi_dm_extra *x, double *in, const char **given);

/* "[0, omega-theta) (here [0, 2))": the valid range of input i of m at the
 * other inputs in[] (NULL: "[0, omega-theta)"), for a message. */
void ssi_dm_cli_range_text(const ssi_dmodel *m, const double *in, int i, char *buf,
                           size_t len);

/* The columns of `ssi peak --model` (H > 1: harmonic balance) and one row
 * of them for the constants p over so's range; returns the ssi_status
 * (its status column).  *truncated (nullable): 1 where a truncation
 * indicator at the maxima is above SSI_HB_TOP_WARN, else 0. */
void ssi_dm_peak_header(FILE *fp, const ssi_dmodel *m, int H, int tail);
int ssi_dm_peak_row(FILE *fp, const ssi_dmodel *m, const ssi_real *p, const ssi_spec_opts *so,
                    int H, int odd, int tail, int *truncated);

/* What a subcommand takes besides the model's inputs: solve's --omega and
 * peak's range with their harmonic-balance options (dm_solve.c), or the
 * caller's own options (x). */
typedef struct ssi_dm_args {
    const char *cmd;           /* "solve", "peak" or the caller's            */
    int range;                 /* 1: --omega-min/--omega-max, 0: --omega     */
    double omega, omin, omax;
    long harmonics;            /* solve, peak: harmonic balance order (1 = KB) */
    int odd;                   /* solve, peak: odd harmonics only             */
    const char *hout;          /* solve: --harmonics-out FILE, or NULL        */
    const ssi_dm_extra *x;     /* non-NULL: the caller's options instead of
                                  --omega or the range                       */
    const char **given;        /* nullable: each input's option text, NULL
                                  where the default applies                 */
    int tail;                  /* solve: the slaved tail (--tail)             */
} ssi_dm_args;

/* ssi_dm_cli_parse with a's options (a->x NULL: solve's or peak's). */
int ssi_dm_cli_parse_args(const ssi_dmodel *m, int argc, char **argv, ssi_dm_args *a,
                          double *in);

/* Continuation of `ssi solve` (ssi.c), for any model. */
int ssi_solve_continuation(const ssi_model *m, const ssi_real *p, double omega,
                           ssi_real *z, double *reached, int *halvings_out);

#endif
