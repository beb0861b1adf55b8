/*
 * ssi host: the --harmonics options of spectrum, peak, verify and findings
 * and the HB rows of `ssi spectrum --harmonics` (hb_commands.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hb_commands.h"
#include "options.h"
#include "variant_model.h"

int ssi_hb_opt_harmonics(const char *arg, long *H)
{
    return ssi_opt_integer("harmonics", arg, 1, SSI_HB_H_MAX, H) != 0 ? -1 : 0;
}

int ssi_hb_opt_check(const char *cmd, long H, int odd)
{
    (void)cmd;
    if (odd && H < 2) {
        ssi_opt_error("--odd: needs --harmonics H with H in [2, %d]", SSI_HB_H_MAX);
        return -1;
    }
    return 0;
}

int ssi_hb_variant_model(const char *cmd, const ssi_cli_model *mo, const ssi_dmodel **dm,
                         ssi_real *p)
{
    double din[SSI_DM_NIN_MAX];

    if (ssi_variant_declared(mo, dm, din, p) != 0 || (*dm)->base.nz != mo->model->nz) {
        ssi_opt_error("%s: --harmonics: variant '%s' has no declared model with its unknowns "
                      "(derive/models/); use --model", cmd, mo->model->name);
        return -1;
    }
    return 0;
}

int ssi_hb_spec_open(ssi_hb_spec *s, FILE *fp, const ssi_dmodel *m, const ssi_real *p, int H,
                     int odd, int flags)
{
    memset(s, 0, sizeof *s);
    s->fp = fp;
    s->m = m;
    s->p = p;
    s->H = H;
    s->odd = odd;
    s->flags = flags;
    s->first_status = SSI_SUCCESS;
    s->omega_failed = NAN;
    return ssi_hb_host_alloc(&s->w);
}

void ssi_hb_spec_close(ssi_hb_spec *s)
{
    ssi_hb_host_free(&s->w);
}

/* ssi_hb_csv_* end their line; the KB columns go after it. */
static void put_trimmed(FILE *fp, char *buf, size_t len)
{
    if (len > 0 && buf[len - 1] == '\n')
        buf[--len] = '\0';
    fputs(buf, fp);
}

void ssi_hb_spec_header(ssi_hb_spec *s)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&buf, &len);

    if (mem == NULL) {
        s->fp = NULL;
        return;
    }
    ssi_hb_csv_header(mem, s->m, s->w.tail);
    fclose(mem);
    put_trimmed(s->fp, buf, len);
    free(buf);
    if (s->flags & SSI_CSV_BRANCH)
        fputs(",branch", s->fp);
    if (s->flags & SSI_CSV_KIND)
        fputs(",kind", s->fp);
    fputc('\n', s->fp);
}

int ssi_hb_spec_put(ssi_hb_spec *s, const ssi_hb_point *h, int kb_ok, int branch, int kind)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *mem;

    if (kb_ok && h->status != SSI_SUCCESS) {
        if (s->failures++ == 0) {
            s->first_status = h->status;
            s->omega_failed = h->omega;
        }
    } else if (kb_ok && ssi_hb_point_truncated(h)) {
        s->truncated++;
    }
    if (kb_ok && h->status == SSI_SUCCESS && ssi_hb_point_unsettled(h))
        s->unsettled++;
    mem = open_memstream(&buf, &len);
    if (mem == NULL)
        return 1;
    ssi_hb_csv_row(mem, h);
    fclose(mem);
    put_trimmed(s->fp, buf, len);
    free(buf);
    if (s->flags & SSI_CSV_BRANCH)
        fprintf(s->fp, ",%d", branch);
    if (s->flags & SSI_CSV_KIND)
        fprintf(s->fp, ",%s", kb_ok ? ssi_spec_kind_name(kind) : "");
    fputc('\n', s->fp);
    return ferror(s->fp) ? 1 : 0;
}

int ssi_hb_spec_row(ssi_hb_spec *s, const ssi_spec_row *r)
{
    ssi_hb_point h;
    ssi_real z[SSI_NZ_MAX];
    int i;

    ssi_hb_point_start(&h, s->m, s->H, s->odd, r->omega, r->status);
    h.tail = s->w.tail;
    if (r->status == SSI_SUCCESS) {
        for (i = 0; i < r->nz && i < SSI_NZ_MAX; i++)
            z[i] = (ssi_real)r->z[i];
        ssi_hb_point_solve(&s->w, s->m, s->p, r->omega, z, s->H, s->odd, &h);
    }
    return ssi_hb_spec_put(s, &h, r->status == SSI_SUCCESS, r->branch, r->kind);
}
