/*
 * ssi host: case-ordered streaming, the progress bar and the exit verdict
 * of `ssi study` (study_emit.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <string.h>
#include <time.h>
#include <unistd.h>

#include "options.h"
#include "study_emit.h"

/* Default reorder window, in cases per thread. */
#define WINDOW_PER_THREAD 16

typedef struct stream_ctx {
    ssi_study_work_fn work;
    void *user;
    ssi_study_emit *e;
} stream_ctx;

static double now_wall(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void draw_progress(const ssi_study_emit *x, int final)
{
    const int width = 30;
    double frac = x->total > 0 ? (double)x->done / (double)x->total : 1.0;
    int fill = (int)(frac * width + 0.5), i;
    double el = now_wall() - x->t_start;

    fputs("\rssi study: [", stderr);
    for (i = 0; i < width; i++)
        fputc(i < fill ? '#' : ' ', stderr);
    fprintf(stderr, "] %ld/%ld cases, %.0f s", x->done, x->total, el);
    if (x->done > 0 && !final)
        fprintf(stderr, ", ~%.0f s left  ",
                el / (double)x->done * (double)(x->total - x->done));
    else
        fputs("            ", stderr);
    if (final)
        fputc('\n', stderr);
    fflush(stderr);
}

static int work_item(long j, char **buf, size_t *len, void *user)
{
    const stream_ctx *s = (const stream_ctx *)user;

    return s->work(j, buf, len, s->user);
}

static int sink_item(long j, int status, const char *buf, size_t len, void *user)
{
    ssi_study_emit *x = ((stream_ctx *)user)->e;
    double t;

    (void)j;
    if (len > 0 && fwrite(buf, 1, len, x->fp) != len)
        return 1;
    if (status != SSI_SUCCESS && x->failures++ == 0)
        x->first_fail = status;
    x->done++;
    if (x->progress) {
        t = now_wall();
        if (t - x->last_progress >= 0.1) {
            x->last_progress = t;
            draw_progress(x, 0);
        }
    }
    return ferror(x->fp) ? 1 : 0;
}

int ssi_study_stream(long count, int window, int threads, ssi_study_work_fn work, void *user,
                     FILE *fp, ssi_study_emit *e)
{
    stream_ctx s;
    int rc;

    memset(e, 0, sizeof *e);
    e->fp = fp;
    e->total = count;
    e->first_fail = SSI_SUCCESS;
    e->progress = isatty(STDERR_FILENO);
    e->t_start = e->last_progress = now_wall();
    if (threads <= 0)
        threads = ssi_study_default_threads();
    s.work = work;
    s.user = user;
    s.e = e;
    rc = ssi_study_run(count, window > 0 ? window : WINDOW_PER_THREAD * threads, threads,
                       work_item, sink_item, &s);
    if (e->progress)
        draw_progress(e, 1);
    return rc != 0 || ferror(fp);
}

int ssi_study_finish(ssi_out *out, int rc, const ssi_study_emit *e, int allow_partial)
{
    if (rc != 0) {
        ssi_out_fail(out);
        return SSI_EXIT_FAILURE;
    }
    if (ssi_out_commit(out) != 0)
        return SSI_EXIT_FAILURE;
    if (e->failures > 0) {
        ssi_opt_error("study: %ld of %ld cases did not converge (first: %s)%s", e->failures,
                      e->total, ssi_status_name(e->first_fail),
                      allow_partial ? "" : "; see the status column");
        return allow_partial ? SSI_EXIT_OK : SSI_EXIT_NOCONV;
    }
    return SSI_EXIT_OK;
}
