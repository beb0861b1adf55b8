/*
 * ssi host: the case grid, shards and the ordered OpenMP runner behind
 * `ssi study` (study.h).  Cases are independent, so a case's bytes depend
 * only on its inputs; emitting them in case order makes the output the
 * same for any thread count.
 */
#define _POSIX_C_SOURCE 200809L

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "study.h"

void ssi_study_init(ssi_study *s)
{
    memset(s, 0, sizeof *s);
    s->ncases = 1;
}

int ssi_study_add(ssi_study *s, const ssi_vary *v, const char *arg,
                  const ssi_cli_model *base)
{
    long n = ssi_vary_count(v);
    int i;

    if (s->nvary >= SSI_STUDY_MAX_VARY) {
        ssi_opt_error("--vary: invalid value '%s': at most %d --vary options",
                      arg, SSI_STUDY_MAX_VARY);
        return -1;
    }
    for (i = 0; i < s->nvary; i++)
        if (s->vary[i].input == v->input) {
            ssi_opt_error("--vary: invalid value '%s': %s is already varied",
                          arg, v->name);
            return -1;
        }
    if (base != NULL && base->arg[v->input] != NULL) {
        ssi_opt_error("--vary: invalid value '%s': %s is also set by --%s",
                      arg, v->name, v->name);
        return -1;
    }
    if (n < 1 || s->ncases > SSI_STUDY_MAX_CASES / n) {
        ssi_opt_error("--vary: invalid value '%s': the grid would exceed %ld "
                      "cases", arg, SSI_STUDY_MAX_CASES);
        return -1;
    }
    s->vary[s->nvary] = *v;
    s->count[s->nvary] = n;
    s->nvary++;
    s->ncases *= n;
    return 0;
}

void ssi_study_digits(const ssi_study *s, long c, long *idx)
{
    int i;

    for (i = s->nvary - 1; i >= 0; i--) {
        idx[i] = c % s->count[i];
        c /= s->count[i];
    }
}

void ssi_study_values(const ssi_study *s, long c, double *values)
{
    long idx[SSI_STUDY_MAX_VARY];
    int i;

    ssi_study_digits(s, c, idx);
    for (i = 0; i < s->nvary; i++)
        values[i] = ssi_vary_value(&s->vary[i], idx[i]);
}

int ssi_study_case_model(const ssi_study *s, long c,
                         const ssi_cli_model *base, ssi_cli_model *out,
                         ssi_study_text *text)
{
    double v[SSI_STUDY_MAX_VARY];
    int i;

    ssi_study_values(s, c, v);
    *out = *base;
    /* All inputs first, one finish: validating after each would reject a
     * combination (ebar = 1.5 with omega-theta = 2) on the way to it. */
    for (i = 0; i < s->nvary; i++) {
        ssi_opt_format_double(text->t[i], sizeof text->t[i], v[i]);
        out->arg[s->vary[i].input] = text->t[i];
    }
    return ssi_opt_model_finish(out);
}


int ssi_parse_shard(const char *opt, const char *arg, ssi_shard *sh)
{
    const char *slash = arg != NULL ? strchr(arg, '/') : NULL;
    long k, n;

    if (slash == NULL ||
        ssi_parse_count(slash + 1, strlen(slash + 1), 1, 1000000L, &n) != 0 ||
        ssi_parse_count(arg, (size_t)(slash - arg), 1, n, &k) != 0) {
        ssi_opt_error("--%s: invalid value '%s': expected k/N with integers "
                      "1 <= k <= N <= 1000000", opt, arg != NULL ? arg : "");
        return -1;
    }
    sh->k = k;
    sh->n = n;
    return 0;
}

long ssi_shard_size(const ssi_shard *sh, long ncases)
{
    long first = sh->k - 1;

    return first >= ncases ? 0 : (ncases - first + sh->n - 1) / sh->n;
}

long ssi_shard_case(const ssi_shard *sh, long j)
{
    return (sh->k - 1) + j * sh->n;
}

void ssi_study_tally_add(ssi_study_tally *t, long flagged, long rows)
{
#pragma omp atomic update
    t->flagged += flagged;
#pragma omp atomic update
    t->rows += rows;
}

int ssi_study_default_threads(void)
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

typedef struct slot {
    char *buf;
    size_t len;
    int status;
    int ready;
} slot;

static void short_sleep(void)
{
    struct timespec ts = {0, 20000}; /* 20 us */

    nanosleep(&ts, NULL);
}

int ssi_study_run(long count, int window, int threads,
                  ssi_study_work_fn work, ssi_study_sink_fn sink, void *user)
{
    slot *ring;
    long next = 0, emitted = 0;
    int stop = 0;

    if (window < 1)
        window = 1;
    ring = calloc((size_t)window, sizeof *ring);
    if (ring == NULL) {
        ssi_opt_error("study: out of memory for a window of %d cases", window);
        return 1;
    }
    if (threads <= 0)
        threads = ssi_study_default_threads();
    (void)threads;

#ifdef _OPENMP
#pragma omp parallel num_threads(threads) default(none) \
    shared(ring, next, emitted, stop, count, window, work, sink, user)
#endif
    {
        for (;;) {
            long j, e;
            int st, halt;
            char *buf = NULL;
            size_t len = 0;

#ifdef _OPENMP
#pragma omp atomic capture
#endif
            j = next++;
            if (j >= count)
                break;
            /* The item at the head (j == emitted) never waits, so some
             * thread always makes progress. */
            for (;;) {
#ifdef _OPENMP
#pragma omp atomic read
#endif
                e = emitted;
#ifdef _OPENMP
#pragma omp atomic read
#endif
                halt = stop;
                if (halt || j < e + window)
                    break;
                short_sleep();
            }
            if (halt)
                break;
            st = work(j, &buf, &len, user);
#ifdef _OPENMP
#pragma omp critical(ssi_study_emit)
#endif
            {
                slot *sl = &ring[j % window];
                sl->buf = buf;
                sl->len = len;
                sl->status = st;
                sl->ready = 1;
                while (!stop && ring[emitted % window].ready) {
                    slot *h = &ring[emitted % window];
                    int rc = sink(emitted, h->status, h->buf, h->len, user);
                    free(h->buf);
                    h->buf = NULL;
                    h->ready = 0;
                    if (rc != 0) {
#ifdef _OPENMP
#pragma omp atomic write
#endif
                        stop = rc;
                    }
#ifdef _OPENMP
#pragma omp atomic update
#endif
                    emitted++;
                }
            }
        }
    }
    {
        int i;
        for (i = 0; i < window; i++)
            free(ring[i].buf);
    }
    free(ring);
    return stop;
}
