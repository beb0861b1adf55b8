/*
 * ssi-bench: the time of ssi-derive (run as a child process into a
 * temporary directory, its own timing lines parsed) and the operation
 * counts of the generated code (the banner of ssi_gen.h) (bench.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"

extern char **environ;

static double wall_seconds(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void remove_tree_flat(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char path[PATH_MAX];

    if (d != NULL) {
        while ((e = readdir(d)) != NULL) {
            if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
                continue;
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            unlink(path);
        }
        closedir(d);
    }
    rmdir(dir);
}

/* Parse ssi-derive's stdout; returns 0 when the timing line was found. */
static int parse_derive_output(const char *text, int model, derive_info *di)
{
    const char *line = strstr(text, model ? "ssi-derive: " : "ssi-derive: derivation ");
    const char *a;

    if (model) {
        /* one line for the whole run: derivation, CSE and emission */
        di->emission = di->audit = 0.0;
        return line != NULL &&
                       sscanf(line, "ssi-derive: %*d model file(s) in %lf s; operations "
                                    "%ld -> %ld", &di->derivation, &di->ops_before,
                              &di->ops_after) == 3
                   ? 0 : -1;
    }
    if (line == NULL ||
        sscanf(line, "ssi-derive: derivation %lf s, CSE + emission %lf s; "
                     "operations %ld -> %ld", &di->derivation, &di->emission,
               &di->ops_before, &di->ops_after) != 4)
        return -1;
    a = strstr(text, "ssi-derive: audit ");
    di->audit = 0.0;
    if (a != NULL && sscanf(a, "ssi-derive: audit %lf", &di->audit) != 1)
        di->audit = 0.0;
    return 0;
}

/* Run `derive --out TMP --variants` (or, with model non-NULL,
 * `derive --model model --out TMP`) once; stdout into buf. */
static int run_derive_once(const char *derive, const char *model,
                           char *buf, size_t cap, double *wall, char *why,
                           size_t whylen)
{
    char tmpl[] = "/tmp/ssi-bench-derive-XXXXXX";
    char *dir = mkdtemp(tmpl);
    char *argv[6];
    int pfd[2], status, rc = -1;
    pid_t pid;
    posix_spawn_file_actions_t fa;
    size_t len = 0;
    ssize_t got;
    double t0;

    if (dir == NULL) {
        snprintf(why, whylen, "mkdtemp: %s", strerror(errno));
        return -1;
    }
    if (pipe(pfd) != 0) {
        snprintf(why, whylen, "pipe: %s", strerror(errno));
        rmdir(dir);
        return -1;
    }
    argv[0] = strdup(derive);
    argv[1] = strdup(model != NULL ? "--model" : "--out");
    argv[2] = strdup(model != NULL ? model : dir);
    argv[3] = strdup(model != NULL ? "--out" : "--variants");
    argv[4] = model != NULL ? strdup(dir) : NULL;
    argv[5] = NULL;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, pfd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, pfd[0]);
    posix_spawn_file_actions_addclose(&fa, pfd[1]);
    t0 = wall_seconds();
    if (posix_spawn(&pid, derive, &fa, NULL, argv, environ) != 0) {
        snprintf(why, whylen, "cannot run %s: %s", derive, strerror(errno));
        close(pfd[0]);
        close(pfd[1]);
        goto done;
    }
    close(pfd[1]);
    while ((got = read(pfd[0], buf + len, cap - 1 - len)) > 0 ||
           (got < 0 && errno == EINTR))
        if (got > 0)
            len += (size_t)got;
    buf[len] = '\0';
    close(pfd[0]);
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    *wall = wall_seconds() - t0;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        if (WIFSIGNALED(status))
            snprintf(why, whylen, "%s died of signal %d", derive,
                     WTERMSIG(status));
        else
            snprintf(why, whylen, "%s exited with status %d", derive,
                     WEXITSTATUS(status));
        goto done;
    }
    rc = 0;
done:
    posix_spawn_file_actions_destroy(&fa);
    for (status = 0; status < 5; ++status)
        free(argv[status]);
    remove_tree_flat(dir);
    return rc;
}

void bench_time_derive(const char *derive, const char *model,
                       int repeats, derive_info *di)
{
    char out[8192];
    double walls[64];
    int r;

    memset(di, 0, sizeof *di);
    if (access(derive, X_OK) != 0) {
        di->ran = -1;
        snprintf(di->why, sizeof di->why, "no executable ssi-derive at %s",
                 derive);
        return;
    }
    if (repeats > 64)
        repeats = 64;
    for (r = 0; r < repeats; ++r) {
        if (run_derive_once(derive, model, out, sizeof out, &walls[r],
                            di->why, sizeof di->why) != 0) {
            di->ran = -1;
            return;
        }
        if (parse_derive_output(out, model != NULL, di) != 0) {
            di->ran = -1;
            snprintf(di->why, sizeof di->why,
                     "unrecognised output of %s", derive);
            return;
        }
    }
    di->wall = bench_median(walls, repeats);
    di->model = model != NULL;
    di->ran = 1;
}

/* "N -> M" at the end of a banner row: 0, or -1 when line is no row. */
static int banner_row(const char *line, long *before, long *after)
{
    const char *arrow = strstr(line, "->"), *q;
    char *end;

    if (arrow == NULL)
        return -1;
    for (q = arrow; q > line && q[-1] == ' '; --q)
        ;
    while (q > line && q[-1] >= '0' && q[-1] <= '9')
        --q;
    *before = strtol(q, &end, 10);
    if (end == q)
        return -1;
    *after = strtol(arrow + 2, &end, 10);
    return end == arrow + 2 ? -1 : 0;
}

/* The banner of ssi_gen.h ends on "total  10917 ->   4133"; a declared
 * model's (generated/ssi_dm_NAME.c) has one row per part and no total,
 * so its rows are summed. */
void bench_read_ops(const char *path, ops_info *oi)
{
    FILE *fp = fopen(path, "r");
    char line[512];
    int in_banner = 0, rows = 0;
    long before, after, sum_before = 0, sum_after = 0;

    memset(oi, 0, sizeof *oi);
    snprintf(oi->path, sizeof oi->path, "%s", path);
    if (fp == NULL)
        return;
    while (fgets(line, sizeof line, fp) != NULL) {
        if (strstr(line, "Operation counts") != NULL)
            in_banner = 1;
        if (in_banner) {
            const char *t = strstr(line, " total ");
            if (t != NULL && sscanf(t, " total %ld -> %ld", &oi->without_cse,
                                    &oi->with_cse) == 2) {
                oi->ok = 1;
                break;
            }
            if (banner_row(line, &before, &after) == 0) {
                sum_before += before;
                sum_after += after;
                ++rows;
            }
            if (strstr(line, "*/") != NULL) {
                if (rows > 0) {
                    oi->without_cse = sum_before;
                    oi->with_cse = sum_after;
                    oi->ok = 1;
                    break;
                }
                in_banner = 0;
            }
        }
    }
    fclose(fp);
}

/* ssi-derive next to this executable (both are built into the build dir). */
void bench_default_derive_path(char *buf, size_t len)
{
    char self[PATH_MAX - 16];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    char *slash;

    if (n <= 0) {
        snprintf(buf, len, "ssi-derive");
        return;
    }
    self[n] = '\0';
    slash = strrchr(self, '/');
    if (slash != NULL)
        *slash = '\0';
    snprintf(buf, len, "%s/ssi-derive", self);
}
