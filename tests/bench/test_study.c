/*
 * test_study: the engine of `ssi study` (runtime/host/study.c): case digits
 * in mixed radix, per-case models, --shard partitions, and the ordered
 * runner (strict case order, bounded window, stop from the sink) with
 * uneven work on 1, 2 and 4 threads.
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "study.h"

static int nfail;

#define CHECK(cond, ...)                                                    \
    do {                                                                    \
        if (!(cond)) {                                                      \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);                     \
            printf(__VA_ARGS__);                                            \
            printf("\n");                                                   \
            nfail++;                                                        \
        }                                                                   \
    } while (0)

/* getopt code of model option name, from the shared option table. */
static int option_code(const char *name)
{
    struct option lo[SSI_OPT_MODEL_COUNT + 1];
    int i, n = ssi_opt_longopts(lo, sizeof lo / sizeof lo[0], NULL);

    for (i = 0; i < n; i++)
        if (strcmp(lo[i].name, name) == 0)
            return lo[i].val;
    return -1;
}

static void test_grid(void)
{
    ssi_study st;
    ssi_vary v;
    ssi_cli_model base, mk;
    ssi_study_text text;
    long idx[SSI_STUDY_MAX_VARY], c, seen = 0;
    double val[SSI_STUDY_MAX_VARY];
    const char *args[3] = {"chi=3:100:20", "ebar=0:0.3:7", "alpha=0,0.1,1"};
    int i;

    ssi_opt_model_init(&base);
    ssi_study_init(&st);
    CHECK(st.ncases == 1, "empty study has %ld cases", st.ncases);
    for (i = 0; i < 3; i++) {
        CHECK(ssi_parse_vary("vary", args[i], &v) == 0, "parse %s", args[i]);
        CHECK(ssi_study_add(&st, &v, args[i], &base) == 0, "add %s", args[i]);
    }
    CHECK(st.ncases == 20 * 7 * 3, "ncases %ld", st.ncases);
    /* Last --vary fastest, and digits invert the numbering. */
    ssi_study_digits(&st, 1, idx);
    CHECK(idx[0] == 0 && idx[1] == 0 && idx[2] == 1, "case 1 digits %ld %ld %ld",
          idx[0], idx[1], idx[2]);
    ssi_study_digits(&st, 3, idx);
    CHECK(idx[0] == 0 && idx[1] == 1 && idx[2] == 0, "case 3 digits %ld %ld %ld",
          idx[0], idx[1], idx[2]);
    for (c = 0; c < st.ncases; c++) {
        ssi_study_digits(&st, c, idx);
        if ((idx[0] * 7 + idx[1]) * 3 + idx[2] == c && idx[0] < 20 &&
            idx[1] < 7 && idx[2] < 3)
            seen++;
    }
    CHECK(seen == st.ncases, "digits round trip %ld of %ld", seen, st.ncases);
    ssi_study_values(&st, st.ncases - 1, val);
    CHECK(val[0] == 100.0 && val[1] == 0.3 && val[2] == 1.0,
          "last case values %g %g %g", val[0], val[1], val[2]);

    /* The per-case model carries the case's inputs. */
    CHECK(ssi_study_case_model(&st, 2 * 21 + 4 * 3 + 1, &base, &mk, &text) == 0,
          "case model");
    CHECK(mk.in.chi == ssi_vary_value(&st.vary[0], 2) &&
          mk.in.ebar == ssi_vary_value(&st.vary[1], 4) && mk.in.alpha == 0.1,
          "case model inputs chi=%g ebar=%g alpha=%g", mk.in.chi, mk.in.ebar,
          mk.in.alpha);

    /* A name twice, or also given as a plain option, is refused. */
    CHECK(ssi_parse_vary("vary", "chi=5,6", &v) == 0, "parse chi list");
    CHECK(ssi_study_add(&st, &v, "chi=5,6", &base) != 0, "duplicate vary");
    ssi_study_init(&st);
    CHECK(ssi_opt_model(option_code("chi"), "50", &base) == 1,
          "set --chi");
    CHECK(ssi_study_add(&st, &v, "chi=5,6", &base) != 0, "vary of a set option");
}

static void test_combination_validated_once(void)
{
    /* ebar = 1.5 is valid only together with omega-theta = 2; applying the
     * inputs one at a time would reject it on the way. */
    ssi_study st;
    ssi_vary v;
    ssi_cli_model base, mk;
    ssi_study_text text;

    ssi_opt_model_init(&base);
    ssi_study_init(&st);
    CHECK(ssi_parse_vary("vary", "ebar=1.5", &v) == 0, "parse ebar");
    CHECK(ssi_study_add(&st, &v, "ebar=1.5", &base) == 0, "add ebar");
    CHECK(ssi_parse_vary("vary", "omega-theta=2", &v) == 0, "parse ot");
    CHECK(ssi_study_add(&st, &v, "omega-theta=2", &base) == 0, "add ot");
    CHECK(ssi_study_case_model(&st, 0, &base, &mk, &text) == 0,
          "ebar 1.5 with omega-theta 2 accepted");
    CHECK(mk.in.ebar == 1.5 && mk.in.omega_theta == 2.0, "inputs %g %g",
          mk.in.ebar, mk.in.omega_theta);
}

static void test_shards(void)
{
    static const char *bad[] = {"0/3", "4/3", "a/b", "3", "1/0", "-1/2",
                                "1/2x", "/2", "1/", " 1/2", "1/2000000"};
    ssi_shard sh;
    long ncases, n, k, j, total;
    unsigned char *hit;
    size_t i;

    for (i = 0; i < sizeof bad / sizeof bad[0]; i++)
        CHECK(ssi_parse_shard("shard", bad[i], &sh) != 0, "accepted '%s'",
              bad[i]);
    CHECK(ssi_parse_shard("shard", "2/5", &sh) == 0 && sh.k == 2 && sh.n == 5,
          "2/5");
    for (ncases = 1; ncases <= 23; ncases += 11) {
        hit = calloc((size_t)ncases, 1);
        for (n = 1; n <= 30 && hit != NULL; n++) {
            memset(hit, 0, (size_t)ncases);
            total = 0;
            for (k = 1; k <= n; k++) {
                sh.k = k;
                sh.n = n;
                for (j = 0; j < ssi_shard_size(&sh, ncases); j++) {
                    long c = ssi_shard_case(&sh, j);
                    if (c >= 0 && c < ncases)
                        hit[c]++;
                    total++;
                }
            }
            for (j = 0; j < ncases; j++)
                CHECK(hit[j] == 1, "ncases %ld N %ld: case %ld in %d shards",
                      ncases, n, j, hit[j]);
            CHECK(total == ncases, "ncases %ld N %ld: %ld cases in shards",
                  ncases, n, total);
        }
        free(hit);
    }
}

/* ---- runner ------------------------------------------------------------- */
typedef struct run_ctx {
    long next_expected;
    long emitted;          /* read by workers: window check           */
    int window;
    int order_errors, window_errors, content_errors;
    long stop_at;
    int sink_after_stop;
} run_ctx;

static int work(long j, char **buf, size_t *len, void *user)
{
    run_ctx *x = (run_ctx *)user;
    struct timespec ts = {0, 0};
    long e;
    char tmp[32];
    int n;

#ifdef _OPENMP
#pragma omp atomic read
#endif
    e = x->emitted;
    if (!(j < e + x->window)) {
#ifdef _OPENMP
#pragma omp atomic update
#endif
        x->window_errors++;
    }
    /* Uneven work: every 7th item is slow, so later items finish first. */
    ts.tv_nsec = (j % 7 == 0) ? 2000000L : (j % 3) * 100000L;
    nanosleep(&ts, NULL);
    n = snprintf(tmp, sizeof tmp, "item %ld\n", j);
    *buf = malloc((size_t)n + 1);
    if (*buf == NULL)
        return -1;
    memcpy(*buf, tmp, (size_t)n + 1);
    *len = (size_t)n;
    return (int)(j % 5);
}

static int sink(long j, int status, const char *buf, size_t len, void *user)
{
    run_ctx *x = (run_ctx *)user;
    char tmp[32];
    int n = snprintf(tmp, sizeof tmp, "item %ld\n", j);

    if (x->stop_at >= 0 && j > x->stop_at)
        x->sink_after_stop++;
    if (j != x->next_expected)
        x->order_errors++;
    if (status != (int)(j % 5) || len != (size_t)n || memcmp(buf, tmp, len))
        x->content_errors++;
    x->next_expected = j + 1;
#ifdef _OPENMP
#pragma omp atomic write
#endif
    x->emitted = j + 1;
    return (x->stop_at >= 0 && j == x->stop_at) ? 7 : 0;
}

static void test_runner(void)
{
    static const int threads[] = {1, 2, 4};
    static const int windows[] = {1, 3, 64};
    size_t t, w;
    run_ctx x;
    int rc;

    for (t = 0; t < 3; t++)
        for (w = 0; w < 3; w++) {
            memset(&x, 0, sizeof x);
            x.window = windows[w];
            x.stop_at = -1;
            rc = ssi_study_run(300, windows[w], threads[t], work, sink, &x);
            CHECK(rc == 0, "threads %d window %d: rc %d", threads[t],
                  windows[w], rc);
            CHECK(x.next_expected == 300, "threads %d window %d: %ld emitted",
                  threads[t], windows[w], x.next_expected);
            CHECK(x.order_errors == 0 && x.content_errors == 0,
                  "threads %d window %d: %d out of order, %d wrong",
                  threads[t], windows[w], x.order_errors, x.content_errors);
            CHECK(x.window_errors == 0,
                  "threads %d window %d: %d items beyond the window",
                  threads[t], windows[w], x.window_errors);
        }
    memset(&x, 0, sizeof x);
    x.window = 8;
    x.stop_at = 40;
    rc = ssi_study_run(300, 8, 2, work, sink, &x);
    CHECK(rc == 7, "stop: rc %d", rc);
    CHECK(x.next_expected == 41 && x.sink_after_stop == 0,
          "stop: emitted %ld, %d after stop", x.next_expected,
          x.sink_after_stop);
    /* Zero items: no calls. */
    memset(&x, 0, sizeof x);
    x.window = 4;
    x.stop_at = -1;
    CHECK(ssi_study_run(0, 4, 2, work, sink, &x) == 0 && x.next_expected == 0,
          "empty run");
}

int main(void)
{
    test_grid();
    test_combination_validated_once();
    test_shards();
    test_runner();
    if (nfail == 0)
        printf("test_study: all checks passed\n");
    return nfail == 0 ? 0 : 1;
}
