/*
 * The foundation springs, dashpots and mass ratios pinned by value against
 * the Richart-Hall-Woods (1970) forms as published for a rigid circular
 * footing of radius R on an elastic half-space, computed here on their own:
 *
 *   horizontal  K = 32 (1 - nu) G R / (7 - 8 nu)   B = (7 - 8 nu) m / (32 (1 - nu) rho R^3)   D = 0.288 / sqrt(B)
 *   rocking     K = 8 G R^3 / (3 (1 - nu))         B = 3 (1 - nu) I / (8 rho R^5)              D = 0.15 / ((1 + B) sqrt(B))
 *   torsion     K = 16 G R^3 / 3                   B = J / (rho R^5)                           D = 0.5 / (1 + 2 B)
 *   dashpot     C = 2 D sqrt(K m) (m: the mass or inertia of the mode),  G = rho Vs^2
 *
 * (docs/model.md: the paper's eq. (28) with its slips corrected), with the
 * inputs converted by Table 1's definitions: density ratio M1/(pi R^2 h1
 * rho), chi = 2 pi Vs/(h1 w_x), units M1 = w_x = R = 1.  Checked for every
 * declared model that has these constants (by name) and for the built-in
 * variants' p[], at the defaults and at points away from them.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ssi_declared.h"

static int failures, checked;

typedef struct rhw {
    double Kv, Cv, Bv, Kphi, Cphi, Bphi, Ktheta, Ctheta, Btheta;
} rhw;

static void published(double nu, double rho, double vs, double iphi, double m, double j, rhw *o)
{
    const double R = 1.0, G = rho * vs * vs;
    double Dv, Dphi, Dtheta;

    o->Kv = 32.0 * (1.0 - nu) * G * R / (7.0 - 8.0 * nu);
    o->Bv = (7.0 - 8.0 * nu) * m / (32.0 * (1.0 - nu) * rho * R * R * R);
    Dv = 0.288 / sqrt(o->Bv);
    o->Cv = 2.0 * Dv * sqrt(o->Kv * m);
    o->Kphi = 8.0 * G * R * R * R / (3.0 * (1.0 - nu));
    o->Bphi = 3.0 * (1.0 - nu) * iphi / (8.0 * rho * pow(R, 5));
    Dphi = 0.15 / ((1.0 + o->Bphi) * sqrt(o->Bphi));
    o->Cphi = 2.0 * Dphi * sqrt(o->Kphi * iphi);
    o->Ktheta = 16.0 * G * R * R * R / 3.0;
    o->Btheta = j / (rho * pow(R, 5));
    Dtheta = 0.5 / (1.0 + 2.0 * o->Btheta);
    o->Ctheta = 2.0 * Dtheta * sqrt(o->Ktheta * j);
}

static void pin(const char *who, const char *name, double got, double want)
{
    checked++;
    /* the same closed forms in another order: rounding only */
    if (!(fabs(got - want) <= 1e-13 * fabs(want))) {
        failures++;
        fprintf(stderr, "FAIL %s: %s = %.17g, published form gives %.17g\n", who, name, got, want);
    }
}

static int pindex(const ssi_model *m, const char *name)
{
    int i;
    for (i = 0; i < m->np; i++)
        if (strcmp(m->param_names[i], name) == 0)
            return i;
    return -1;
}

/* in: h-ratio, chi, nu, density-ratio, gyration-ratio, floor-gyration-ratio */
static void check_point(const double *pt)
{
    const double h1 = pt[0], chi = pt[1], nu = pt[2], dr = pt[3], gr = pt[4], fg = pt[5];
    const double rho = 1.0 / (3.14159265358979323846 * h1 * dr), vs = chi * h1 / (2.0 * 3.14159265358979323846);
    const double j1 = gr * gr;
    int k, i;

    for (k = 0; k < ssi_dmodel_count; k++) {
        const ssi_dmodel *m = ssi_dmodels[k];
        double in[SSI_DM_NIN_MAX], iphi;
        ssi_real p[SSI_DM_NP_MAX];
        const char *names[6] = {"h-ratio", "chi", "nu", "density-ratio", "gyration-ratio", "floor-gyration-ratio"};
        static const char *const cn[9] = {"Kv", "Cv", "Bv", "Kphi", "Cphi", "Bphi", "Ktheta", "Ctheta", "Btheta"};
        rhw want;
        int has_floor;

        if (pindex(&m->base, "Kv") < 0)
            continue;   /* no foundation in this model */
        ssi_dm_defaults(m, in);
        for (i = 0; i < 6; i++) {
            int q = ssi_dm_input_index(m, names[i]);
            if (q >= 0)
                in[q] = pt[i];
        }
        has_floor = ssi_dm_input_index(m, "floor-gyration-ratio") >= 0;
        if (ssi_dm_constants(m, in, p, 0) != SSI_SUCCESS) {
            failures++;
            fprintf(stderr, "FAIL %s: constants rejected\n", m->base.name);
            continue;
        }
        /* What the footing carries, computed here from the inputs: the
         * rocking inertia about the base M1 h1^2 (+ I1 where the floor's
         * rotary inertia is in eq. (2)), the mass M1 and polar inertia J1;
         * for the two-storey model, both floors (M2 = m M1 at h1 + h2). */
        if (pindex(&m->base, "Iphi") < 0 || pindex(&m->base, "Mb") < 0 || pindex(&m->base, "Jb") < 0) {
            failures++;
            fprintf(stderr, "FAIL %s: no Iphi, Mb or Jb (derive/models/rhw.inc needs them)\n", m->base.name);
            continue;
        }
        {
            int q2 = ssi_dm_input_index(m, "mass-ratio-2");
            double mb = 1.0, jb = j1;
            iphi = h1 * h1 + (has_floor ? fg * fg : 0.0);
            if (q2 >= 0) {
                double m2 = in[q2], h2 = in[ssi_dm_input_index(m, "height-ratio-2")] * h1;
                iphi += m2 * (h1 + h2) * (h1 + h2);
                mb += m2;
                jb += m2 * gr * gr;
            }
            pin(m->base.name, "Iphi", (double)p[pindex(&m->base, "Iphi")], iphi);
            pin(m->base.name, "Mb", (double)p[pindex(&m->base, "Mb")], mb);
            pin(m->base.name, "Jb", (double)p[pindex(&m->base, "Jb")], jb);
            published(nu, rho, vs, iphi, mb, jb, &want);
        }
        for (i = 0; i < 9; i++) {
            int q = pindex(&m->base, cn[i]);
            if (q < 0) {
                failures++;
                fprintf(stderr, "FAIL %s: no constant %s\n", m->base.name, cn[i]);
                continue;
            }
            pin(m->base.name, cn[i], (double)p[q], (&want.Kv)[i]);
        }
    }
    /* the built-in variants' p[] (runtime/core/foundation.c) */
    for (k = 0; k < ssi_model_count; k++) {
        const ssi_model *m = ssi_models[k];
        ssi_inputs li;
        ssi_real p[SSI_NP];
        rhw want;
        int rotary = strcmp(m->name, "rotary") == 0;

        ssi_inputs_default(&li);
        li.h_ratio = h1;
        li.chi = chi;
        li.nu = nu;
        li.density_ratio = dr;
        li.gyration_ratio = gr;
        li.floor_gyration_ratio = fg;
        if (ssi_constants(m, &li, p) != SSI_SUCCESS || strcmp(m->name, "rigid") == 0)
            continue;
        published(nu, rho, vs, h1 * h1 + (rotary ? fg * fg : 0.0), 1.0, j1, &want);
        pin(m->name, "Kv", (double)p[SSI_P_KV], want.Kv);
        pin(m->name, "Cv", (double)p[SSI_P_CV], want.Cv);
        pin(m->name, "Kphi", (double)p[SSI_P_KPHI], want.Kphi);
        pin(m->name, "Cphi", (double)p[SSI_P_CPHI], want.Cphi);
        pin(m->name, "Ktheta", (double)p[SSI_P_KTHETA], want.Ktheta);
        pin(m->name, "Ctheta", (double)p[SSI_P_CTHETA], want.Ctheta);
    }
}

int main(void)
{
    static const double pts[][6] = {
        {4.0, 100.0, 0.33, 0.15, 0.70710678118654752, 0.5},   /* Table 1 defaults */
        {1.5, 5.0, 0.25, 0.3, 0.6, 0.8},
        {5.0, 30.0, 0.45, 0.08, 1.1, 0.2},
        {0.7, 3.0, 0.0, 0.5, 0.4, 1.0},
    };
    size_t i;

    for (i = 0; i < sizeof pts / sizeof pts[0]; i++)
        check_point(pts[i]);
    printf("foundation coefficients: %d values pinned against the published RHW forms, %d failures\n",
           checked, failures);
    return failures || checked < 100 ? 1 : 0;
}
