/*
 * fuzz_options: libFuzzer harness for the `ssi` model-option parser
 * (runtime/host/options.c): the input is split at NUL bytes into argv, run
 * through getopt_long with the table of ssi_opt_longopts and the
 * ssi_opt_* handlers.  Accepted input must give valid, finite constants.
 */
#define _GNU_SOURCE
#include <getopt.h>

#include "fuzz_common.h"
#include "options.h"

#define MAX_ARGS 24
#define MAX_ARG_LEN 64

/* The parser prints one error line per bad input to stderr; run the
 * fuzzer with -close_fd_mask=2 (.ci/hardening.sh does) to keep it fast. */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char store[MAX_ARGS][MAX_ARG_LEN + 1];
    char *argv[MAX_ARGS + 2];
    struct option longopts[SSI_OPT_MODEL_COUNT + 3];
    static const struct option extra[] = {
        {"omega", required_argument, NULL, SSI_OPT_USER},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0}};
    ssi_cli_model mo;
    size_t i, start = 0;
    int argc = 1, code, rc, bad = 0, nlong, k;
    double x = 0.0;

    argv[0] = (char *)"ssi-fuzz";
    for (i = 0; i <= size && argc <= MAX_ARGS; i++) {
        if (i == size || data[i] == 0) {
            size_t len = i - start;
            if (len > MAX_ARG_LEN)
                len = MAX_ARG_LEN;
            memcpy(store[argc - 1], data + start, len);
            store[argc - 1][len] = '\0';
            argv[argc] = store[argc - 1];
            argc++;
            start = i + 1;
        }
    }
    argv[argc] = NULL;

    nlong = ssi_opt_longopts(longopts, sizeof longopts / sizeof longopts[0],
                             extra);
    CHECK(nlong == SSI_OPT_MODEL_COUNT + 2, "longopts size");
    ssi_opt_model_init(&mo);
    CHECK(mo.model != NULL, "a default model");
    optind = 0; /* glibc: full re-initialisation of getopt's state */
    opterr = 0;
    while ((code = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        if (code == '?' || code == ':') {
            CHECK(ssi_opt_bad_getopt("fuzz", code, argv, longopts) ==
                      SSI_EXIT_USAGE, "bad_getopt exit status");
            bad = 1;
            continue;
        }
        rc = ssi_opt_model(code, optarg, &mo);
        CHECK(rc >= -1 && rc <= 1, "ssi_opt_model result");
        if (rc < 0)
            bad = 1;
        if (rc == 0 && code == SSI_OPT_USER && optarg != NULL)
            (void)ssi_opt_number("omega", optarg, 0.0, 0, INFINITY, 0, &x);
    }
    if (!bad && ssi_opt_model_finish(&mo) == 0) {
        int which = -1;
        CHECK(ssi_inputs_validate(&mo.in, &which) == SSI_SUCCESS,
              "accepted inputs validate");
        for (k = 0; k < SSI_NP; k++)
            CHECK(isfinite(mo.p[k]), "accepted constants are finite");
    }

    /* Strict number parsing of every argument against a closed range. */
    for (k = 1; k < argc; k++) {
        x = -1.0;
        if (ssi_opt_number("x", argv[k], -1e6, 1, 1e6, 0, &x) == 0)
            CHECK(isfinite(x) && x >= -1e6 && x < 1e6,
                  "ssi_opt_number result in range");
    }
    return 0;
}
