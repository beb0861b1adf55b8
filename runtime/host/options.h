/*
 * ssi host: the model options (--variant and Table 1's inputs) shared by
 * every `ssi` subcommand, plus strict number parsing and the one-line
 * error messages that go with it.  Exit-status constants live here too.
 */
#ifndef SSI_OPTIONS_H
#define SSI_OPTIONS_H

#include <getopt.h>
#include <stddef.h>
#include <stdio.h>

#include "ssi_core.h"

/* Process exit statuses of `ssi`, shared by all subcommands. */
enum ssi_exit {
    SSI_EXIT_OK = 0,       /* success                                       */
    SSI_EXIT_FAILURE = 1,  /* output could not be written                   */
    SSI_EXIT_USAGE = 2,    /* bad option, bad value, missing option         */
    SSI_EXIT_NOCONV = 3    /* a numerical solve failed or was not finite    */
};

/*
 * getopt_long codes.  Model options use SSI_OPT_MODEL_FIRST upwards; a
 * subcommand numbers its own options from SSI_OPT_USER so the two never
 * collide and the subcommand can hand every unknown code to ssi_opt_model.
 */
enum {
    SSI_OPT_MODEL_FIRST = 0x100,
    SSI_OPT_USER = 0x200
};

/* Number of entries ssi_opt_longopts adds (without the terminator). */
#define SSI_OPT_MODEL_COUNT (1 + SSI_IN_COUNT)

/* The model selected on the command line. */
typedef struct ssi_cli_model {
    const ssi_model *model;            /* selected variant                  */
    ssi_inputs in;                     /* parsed inputs (defaults filled)   */
    /* Arguments as given, NULL where the default applies.  Kept so that a
     * range error found only after all options are read (ebar against
     * omega-theta) can still quote what the user typed. */
    const char *arg[SSI_IN_COUNT];
    ssi_real p[SSI_NP];                /* model constants, set by finish    */
} ssi_cli_model;

/* Option name of input id (enum ssi_input_id), NULL out of range, and its
 * value in in. */
const char *ssi_opt_input_name(int id);
double ssi_opt_input_value(const ssi_inputs *in, int id);

/* Defaults: variant "paper" (else the first registered one), Table 1. */
void ssi_opt_model_init(ssi_cli_model *mo);

/*
 * Build a getopt_long table: the model options followed by extra (which
 * must end with an all-zero entry, or be NULL) and a terminator.  Returns
 * the number of entries written before the terminator, or -1 if cap is too
 * small; size buf as SSI_OPT_MODEL_COUNT + entries in extra.
 */
int ssi_opt_longopts(struct option *buf, size_t cap, const struct option *extra);

/*
 * Handle one getopt_long result.  Returns 1 if code was a model option and
 * was accepted, 0 if code is not a model option (the caller handles it),
 * -1 after printing a one-line error (the caller exits SSI_EXIT_USAGE).
 * arg must outlive mo (argv strings do).
 */
int ssi_opt_model(int code, const char *arg, ssi_cli_model *mo);

/*
 * After the getopt loop: parse the numbers, validate the whole set and
 * compute mo->p.  Returns 0, or -1 after printing a one-line error.
 */
int ssi_opt_model_finish(ssi_cli_model *mo);

/* Usage lines for the model options, with defaults and ranges taken from
 * the core and variant names from the model registry. */
void ssi_opt_model_usage(FILE *fp);

/*
 * Strictly parse a number for option `name` (without the leading "--"):
 * rejects empty strings, leading blanks, trailing junk, NaN, infinities and
 * out-of-range (ERANGE) values, then checks the interval lo..hi (each end
 * open or closed; hi may be INFINITY).  Returns 0, or -1 after printing
 * "ssi: --name: invalid value 'arg': expected a number in <range>".
 */
int ssi_opt_number(const char *name, const char *arg, double lo,
                   int lo_closed, double hi, int hi_closed, double *out);

/* An integer in [lo, hi] (a number written as 3 or 3.0), or -1 after one
 * line naming the option, the value and the range. */
int ssi_opt_integer(const char *name, const char *arg, long lo, long hi,
                    long *out);

/* Print "ssi: <message>\n" to stderr: the single error line of a failure. */
void ssi_opt_error(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

/* Report a getopt_long '?' or ':' result for the subcommand cmd, naming
 * the offending argument (longopts: the table passed to getopt_long, to
 * tell an ambiguous abbreviation from an unknown option).  Call with
 * opterr = 0 and an optstring starting with ':'.  Returns SSI_EXIT_USAGE. */
int ssi_opt_bad_getopt(const char *cmd, int code, char *const argv[],
                       const struct option *longopts);

/* Format x so that it reads back to the same double (for messages). */
void ssi_opt_format_double(char *buf, size_t len, double x);

#endif
