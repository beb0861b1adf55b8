/*
 * ssi host: the model-independent options of `ssi study` (study_opts.h).
 */
#include <math.h>
#include <string.h>

#include "hb_commands.h"
#include "options.h"
#include "study_opts.h"

void ssi_study_opts_init(ssi_study_opts *o)
{
    memset(o, 0, sizeof *o);
    o->what = SSI_STUDY_PEAK;
    o->harmonics = 1;
    o->omega_min = SSI_SPEC_OMEGA_MIN;
    o->omega_max = SSI_SPEC_OMEGA_MAX;
    o->output = "-";
}

void ssi_study_longopts(struct option *opts, int base)
{
    static const struct option t[SSI_STUDY_NOPT] = {
        {"vary", required_argument, NULL, SSI_STUDY_OPT_VARY},
        {"what", required_argument, NULL, SSI_STUDY_OPT_WHAT},
        {"grid", required_argument, NULL, SSI_STUDY_OPT_GRID},
        {"omega-min", required_argument, NULL, SSI_STUDY_OPT_OMIN},
        {"omega-max", required_argument, NULL, SSI_STUDY_OPT_OMAX},
        {"shard", required_argument, NULL, SSI_STUDY_OPT_SHARD},
        {"harmonics", required_argument, NULL, SSI_STUDY_OPT_HARM},
        {"odd", no_argument, NULL, SSI_STUDY_OPT_ODD},
        {"output", required_argument, NULL, SSI_STUDY_OPT_OUTPUT},
        {"allow-partial", no_argument, NULL, SSI_STUDY_OPT_PARTIAL},
        {"threads", required_argument, NULL, SSI_STUDY_OPT_THREADS},
        {"window", required_argument, NULL, SSI_STUDY_OPT_WINDOW},
        {"tail", no_argument, NULL, SSI_STUDY_OPT_TAIL},
        {"auto-tail", no_argument, NULL, SSI_STUDY_OPT_AUTO_TAIL}};
    int k;

    for (k = 0; k < SSI_STUDY_NOPT; k++) {
        opts[k] = t[k];
        opts[k].val = base + t[k].val;
    }
    memset(&opts[SSI_STUDY_NOPT], 0, sizeof opts[SSI_STUDY_NOPT]);
}

int ssi_study_opt(int k, const char *arg, ssi_study_opts *o)
{
    switch (k) {
    case SSI_STUDY_OPT_WHAT:
        if (strcmp(arg, "peak") == 0 || strcmp(arg, "spectrum") == 0) {
            o->what = arg[0] == 'p' ? SSI_STUDY_PEAK : SSI_STUDY_SPECTRUM;
            return 0;
        }
        ssi_opt_error("--what: invalid value '%s': expected peak or spectrum", arg);
        return SSI_EXIT_USAGE;
    case SSI_STUDY_OPT_GRID:
        if (ssi_parse_grid("grid", arg, &o->grid) != 0)
            return SSI_EXIT_USAGE;
        o->have_grid = 1;
        o->grid_arg = arg;
        return 0;
    case SSI_STUDY_OPT_OMIN:
    case SSI_STUDY_OPT_OMAX:
        if (ssi_opt_number(k == SSI_STUDY_OPT_OMIN ? "omega-min" : "omega-max", arg, 0.0, 0,
                           INFINITY, 0,
                           k == SSI_STUDY_OPT_OMIN ? &o->omega_min : &o->omega_max) != 0)
            return SSI_EXIT_USAGE;
        *(k == SSI_STUDY_OPT_OMIN ? &o->omin_arg : &o->omax_arg) = arg;
        return 0;
    case SSI_STUDY_OPT_SHARD:
        if (ssi_parse_shard("shard", arg, &o->shard) != 0)
            return SSI_EXIT_USAGE;
        o->have_shard = 1;
        return 0;
    case SSI_STUDY_OPT_HARM:
        return ssi_hb_opt_harmonics(arg, &o->harmonics) != 0 ? SSI_EXIT_USAGE : 0;
    case SSI_STUDY_OPT_ODD:
        o->odd = 1;
        return 0;
    case SSI_STUDY_OPT_TAIL:
    case SSI_STUDY_OPT_AUTO_TAIL:
        return ssi_hb_opt_tail_mode(&o->tail, k == SSI_STUDY_OPT_TAIL ? SSI_HB_TAIL_ALL
                                                                      : SSI_HB_TAIL_AUTO) != 0
                   ? SSI_EXIT_USAGE : 0;
    case SSI_STUDY_OPT_OUTPUT:
        if (arg[0] == '\0') {
            ssi_opt_error("--output: invalid value '': expected a file name or '-'");
            return SSI_EXIT_USAGE;
        }
        o->output = arg;
        return 0;
    case SSI_STUDY_OPT_PARTIAL:
        o->allow_partial = 1;
        return 0;
    case SSI_STUDY_OPT_THREADS:
        return ssi_opt_integer("threads", arg, 1, 1024, &o->threads) != 0 ? SSI_EXIT_USAGE : 0;
    case SSI_STUDY_OPT_WINDOW:
        return ssi_opt_integer("window", arg, 1, 1000000L, &o->window) != 0 ? SSI_EXIT_USAGE : 0;
    default:
        ssi_opt_error("study: internal error: unhandled option %d", k);
        return SSI_EXIT_USAGE;
    }
}

int ssi_study_opts_check(const ssi_study_opts *o)
{
    if (ssi_hb_opt_check("study", o->harmonics, o->odd) != 0 ||
        ssi_hb_opt_tail(o->harmonics, o->tail) != 0)
        return SSI_EXIT_USAGE;
    if (o->have_grid && o->what != SSI_STUDY_SPECTRUM) {
        ssi_opt_error("--grid: invalid value '%s': only with --what spectrum", o->grid_arg);
        return SSI_EXIT_USAGE;
    }
    return ssi_spec_check_range(o->have_grid, o->grid_arg, o->omin_arg, o->omax_arg,
                                o->omega_min, o->omega_max) != SSI_EXIT_OK
               ? SSI_EXIT_USAGE
               : 0;
}

long ssi_study_opts_count(const ssi_study_opts *o, long ncases)
{
    return o->have_shard ? ssi_shard_size(&o->shard, ncases) : ncases;
}

long ssi_study_opts_case(const ssi_study_opts *o, long j)
{
    return o->have_shard ? ssi_shard_case(&o->shard, j) : j;
}
