/*
 * test_core: the solver core's small pieces: status names, input defaults and
 * validation (every bound, NaN, inf), the model registry, ssi_lu_solve, the
 * Richart-Hall-Woods foundation, ssi_constants, ssi_response, Newton errors,
 * the linear guess.
 */
#include <strings.h>

#include "testutil.h"
#include "ssi_models.h"

static int failures;

#define CHECK(cond, ...)                                                       \
    do {                                                                       \
        if (!(cond)) {                                                         \
            printf("FAIL line %d: ", __LINE__);                                \
            printf(__VA_ARGS__);                                               \
            printf("\n");                                                      \
            ++failures;                                                        \
        }                                                                      \
    } while (0)

/* |a-b| <= tol max(|a|,|b|) */
static int close_rel(double a, double b, double tol)
{
    return fabs(a - b) <= tol * fmax(fabs(a), fabs(b));
}

/* ---- ssi_strerror ------------------------------------------------------- */
static void test_strerror(void)
{
    static const int codes[] = {SSI_SUCCESS, SSI_CONTINUE, SSI_EBADPARAM,
                                SSI_ESINGULAR, SSI_EMAXITER, SSI_ENOPROG,
                                SSI_ENONFINITE, SSI_EBADMODEL, SSI_ESTEP};
    const int n = (int)(sizeof codes / sizeof codes[0]);
    const char *unknown = ssi_strerror(9999);
    int i, j;

    CHECK(unknown != NULL && unknown[0] != '\0', "ssi_strerror(9999) empty");
    CHECK(ssi_strerror(-1) != NULL, "ssi_strerror(-1) is NULL");
    for (i = 0; i < n; ++i) {
        const char *s = ssi_strerror(codes[i]);
        CHECK(s != NULL && s[0] != '\0', "ssi_strerror(%d) empty", codes[i]);
        if (s == NULL || unknown == NULL)
            continue;
        CHECK(strcmp(s, unknown) != 0, "ssi_strerror(%d) = unknown-code text '%s'",
              codes[i], s);
        for (j = 0; j < i; ++j) {
            const char *t = ssi_strerror(codes[j]);
            CHECK(t == NULL || strcmp(s, t) != 0, "codes %d and %d share '%s'",
                  codes[i], codes[j], s);
        }
    }
}

/* ---- inputs --------------------------------------------------------------- */
static double *field(ssi_inputs *in, int id) { return ssi_inputs_at(in, id); }

/* ssi_inputs_at is the only id -> field map: each id a distinct double of
 * the struct, together all of it, NULL outside the ids. */
static void test_inputs_at(void)
{
    ssi_inputs in;
    int id, k;

    CHECK(sizeof in == SSI_IN_COUNT * sizeof(double), "ssi_inputs holds %zu bytes, %d ids",
          sizeof in, SSI_IN_COUNT);
    for (id = 0; id < SSI_IN_COUNT; ++id) {
        const double *v = ssi_inputs_at(&in, id);

        CHECK(v != NULL && (const char *)v >= (const char *)&in &&
                  (const char *)v < (const char *)&in + sizeof in,
              "id %d outside the struct", id);
        for (k = 0; k < id; ++k)
            CHECK(ssi_inputs_at(&in, k) != v, "ids %d and %d share a field", k, id);
    }
    CHECK(ssi_inputs_at(&in, -1) == NULL && ssi_inputs_at(&in, SSI_IN_COUNT) == NULL &&
              ssi_inputs_at(NULL, 0) == NULL,
          "ssi_inputs_at outside the ids");
}

/* Expect validation of `in` to fail on input `id`. */
static void expect_bad(const ssi_inputs *in, int id, const char *what, double v)
{
    int bad = -1, rc = ssi_inputs_validate(in, &bad);
    CHECK(rc == SSI_EBADPARAM && bad == id,
          "%s = %.17g: validate returned %d (%s), bad = %d, expected EBADPARAM, bad = %d",
          what, v, rc, ssi_strerror(rc), bad, id);
    rc = ssi_inputs_validate(in, NULL); /* bad is nullable */
    CHECK(rc == SSI_EBADPARAM, "%s = %.17g: validate(in, NULL) returned %d", what, v, rc);
}

/* As expect_bad; when omega_theta <= ebar (= 0 here) both omega_theta and
 * the coupled ebar < omega_theta are violated, and either id is right. */
static void expect_bad_ot(const ssi_inputs *in, int id, const char *what, double v)
{
    int bad = -1, rc;
    if (id != SSI_IN_OMEGA_THETA || in->omega_theta > in->ebar) {
        expect_bad(in, id, what, v);
        return;
    }
    rc = ssi_inputs_validate(in, &bad);
    CHECK(rc == SSI_EBADPARAM && (bad == SSI_IN_OMEGA_THETA || bad == SSI_IN_EBAR),
          "%s = %.17g: validate returned %d, bad = %d", what, v, rc, bad);
}

static void expect_good(const ssi_inputs *in, const char *what, double v)
{
    int bad = -1, rc = ssi_inputs_validate(in, &bad);
    CHECK(rc == SSI_SUCCESS, "%s = %.17g: rejected (%s, bad = %d), should be valid",
          what, v, ssi_strerror(rc), bad);
}

static void test_inputs(void)
{
    ssi_inputs d, in;
    const char *names[SSI_IN_COUNT];
    int id, j, bad = -1, rc;

    ssi_inputs_default(&d);
    /* Table 1 / ssi_core.h defaults, exact. */
    CHECK(d.h_ratio == 4.0 && d.chi == 100.0 && d.nu == 0.33 &&
              d.density_ratio == 0.15 && d.ebar == 0.2 && d.omega_theta == 1.0 &&
              d.zeta_x == 0.05 && d.zeta_theta == 0.05 && d.alpha == 0.1 &&
              d.ga == 1.0 && d.floor_gyration_ratio == 0.5,
          "defaults differ from ssi_core.h");
    CHECK(close_rel(d.gyration_ratio, 1.0 / sqrt(2.0), 1e-15),
          "default gyration_ratio %.17g != 1/sqrt2", d.gyration_ratio);
    rc = ssi_inputs_validate(&d, &bad);
    CHECK(rc == SSI_SUCCESS, "defaults rejected: %s (bad = %d)", ssi_strerror(rc), bad);

    /* Brief's explicit cases. */
    in = d; in.nu = 0.5; expect_bad(&in, SSI_IN_NU, "nu", in.nu);
    in = d; in.alpha = -0.01; expect_bad(&in, SSI_IN_ALPHA, "alpha", in.alpha);
    in = d; in.alpha = 1.01; expect_bad(&in, SSI_IN_ALPHA, "alpha", in.alpha);
    in = d; in.alpha = 0.0; expect_good(&in, "alpha", in.alpha);
    in = d; in.alpha = 1.0; expect_good(&in, "alpha", in.alpha);
    in = d; in.ebar = in.omega_theta; expect_bad(&in, SSI_IN_EBAR, "ebar = omega_theta", in.ebar);
    in = d; in.omega_theta = 0.5; in.ebar = 0.6;
    expect_bad(&in, SSI_IN_EBAR, "ebar > omega_theta", in.ebar);
    in = d; in.ebar = 0.0; expect_good(&in, "ebar", in.ebar);
    in = d; in.ebar = 0.9 * in.omega_theta; expect_good(&in, "ebar", in.ebar);
    in = d; in.ebar = -0.01; expect_bad(&in, SSI_IN_EBAR, "ebar", in.ebar);
    in = d; in.chi = 0.0; expect_bad(&in, SSI_IN_CHI, "chi", in.chi);
    in = d; in.zeta_x = -0.01; expect_bad(&in, SSI_IN_ZETA_X, "zeta_x", in.zeta_x);
    in = d; in.zeta_theta = -0.01; expect_bad(&in, SSI_IN_ZETA_THETA, "zeta_theta", in.zeta_theta);
    in = d; in.nu = 0.0; expect_good(&in, "nu", in.nu);
    in = d; in.nu = 0.49; expect_good(&in, "nu", in.nu);
    in = d; in.nu = -0.01; expect_bad(&in, SSI_IN_NU, "nu", in.nu);

    for (id = 0; id < SSI_IN_COUNT; ++id) {
        double lo = NAN, hi = NAN, *f;
        int loc = -1, hic = -1;
        const char *name = ssi_input_range(id, &lo, &loc, &hi, &hic);

        names[id] = name;
        CHECK(name != NULL && name[0] != '\0', "ssi_input_range(%d) has no name", id);
        if (name == NULL)
            name = "?";
        for (j = 0; j < id; ++j)
            CHECK(names[j] == NULL || strcmp(names[j], name) != 0,
                  "inputs %d and %d share the name %s", j, id, name);
        CHECK(!isnan(lo) && !isnan(hi) && lo < hi && (loc == 0 || loc == 1) &&
                  (hic == 0 || hic == 1),
              "%s: bad range lo=%g (%d) hi=%g (%d)", name, lo, loc, hi, hic);

        /* NaN and +-inf are rejected for every input, with the right id. */
        in = d; f = field(&in, id);
        *f = NAN; expect_bad(&in, id, name, *f);
        *f = HUGE_VAL; expect_bad(&in, id, name, *f);
        *f = -HUGE_VAL; expect_bad(&in, id, name, *f);

        /* Each finite bound: on it (accepted iff closed) and just outside. */
        if (id == SSI_IN_OMEGA_THETA)
            d.ebar = 0.0; /* keep ebar < omega_theta out of the way */
        if (isfinite(lo)) {
            double out = lo - fmax(1e-9, 1e-9 * fabs(lo));
            in = d; f = field(&in, id);
            *f = lo;
            if (loc)
                expect_good(&in, name, lo);
            else
                expect_bad_ot(&in, id, name, lo);
            *f = out; expect_bad_ot(&in, id, name, out);
        }
        if (isfinite(hi) && id != SSI_IN_EBAR) {
            double out = hi + fmax(1e-9, 1e-9 * fabs(hi));
            in = d; f = field(&in, id);
            *f = hi;
            if (hic)
                expect_good(&in, name, hi);
            else
                expect_bad(&in, id, name, hi);
            *f = out; expect_bad(&in, id, name, out);
        }
        ssi_inputs_default(&d);
    }
}

/* ---- registry ------------------------------------------------------------- */
static void test_registry(void)
{
    static const char *const want[3] = {"paper", "rotary", "rigid"};
    const ssi_model *direct[3];
    int i, j;

    direct[0] = &ssi_model_paper;
    direct[1] = &ssi_model_rotary;
    direct[2] = &ssi_model_rigid;
    CHECK(ssi_model_count >= 3, "ssi_model_count = %d", ssi_model_count);
    for (i = 0; i < 3; ++i) {
        int found = 0;
        const ssi_model *m = direct[i];
        CHECK(tu_is(m, want[i]), "model %d is named %s, expected %s", i,
              m->name ? m->name : "(null)", want[i]);
        for (j = 0; j < ssi_model_count; ++j)
            if (ssi_models[j] == m)
                ++found;
        CHECK(found == 1, "%s appears %d times in ssi_models[]", want[i], found);
        CHECK(m->nz == 4 && m->nz <= SSI_NZ_MAX, "%s: nz = %d", want[i], m->nz);
        CHECK(m->np >= 1 && m->np <= SSI_NP, "%s: np = %d", want[i], m->np);
        CHECK(m->residual != NULL && m->z_names != NULL && m->param_names != NULL &&
                  m->description != NULL,
              "%s: missing residual/names/description", want[i]);
        if (m->z_names)
            for (j = 0; j < m->nz; ++j)
                CHECK(m->z_names[j] != NULL && m->z_names[j][0] != '\0',
                      "%s: z_names[%d] empty", want[i], j);
        if (m->param_names)
            for (j = 0; j < m->np; ++j)
                CHECK(m->param_names[j] != NULL && m->param_names[j][0] != '\0',
                      "%s: param_names[%d] empty", want[i], j);
    }
}

/* ---- ssi_lu_solve ------------------------------------------------------- */
static void test_lu(void)
{
    /* Needs pivoting (zero leading entry); solution x = (1, -2, 3, 0.5). */
    double a[16] = {0.0, 2.0, -1.0, 4.0,
                    3.0, 1.0, 0.5, -2.0,
                    1.0, -1.0, 2.0, 1.0,
                    -2.0, 0.5, 1.0, 3.0};
    const double x[4] = {1.0, -2.0, 3.0, 0.5};
    double b[4], a0[16], err = 0.0;
    int i, j, rc;

    memcpy(a0, a, sizeof a);
    for (i = 0; i < 4; ++i) {
        b[i] = 0.0;
        for (j = 0; j < 4; ++j)
            b[i] += a[i * 4 + j] * x[j];
    }
    rc = ssi_lu_solve(4, a, b);
    CHECK(rc == SSI_SUCCESS, "lu 4x4 returned %s", ssi_strerror(rc));
    for (i = 0; i < 4; ++i)
        err = fmax(err, fabs(b[i] - x[i]));
    /* cond(A) ~ 10: a backward-stable LU is good to ~1e-15 */
    CHECK(err <= 1e-13, "lu 4x4 error %.3g", err);
    printf("ssi_lu_solve 4x4: max error %.3g (tol 1e-13)\n", err);

    {   /* n = 1 and a 2x2 that needs a row swap */
        double a1[1] = {4.0}, b1[1] = {2.0};
        double a2[4] = {0.0, 1.0, 2.0, 3.0}, b2[2] = {1.0, 8.0};
        rc = ssi_lu_solve(1, a1, b1);
        CHECK(rc == SSI_SUCCESS && b1[0] == 0.5, "lu 1x1: %d %g", rc, b1[0]);
        rc = ssi_lu_solve(2, a2, b2);
        CHECK(rc == SSI_SUCCESS && fabs(b2[0] - 2.5) < 1e-15 && fabs(b2[1] - 1.0) < 1e-15,
              "lu 2x2: %d %g %g", rc, b2[0], b2[1]);
    }
    {   /* singular: proportional rows (exact zero pivot), a zero column */
        double s2[4] = {1.0, 2.0, 2.0, 4.0}, bs2[2] = {1.0, 1.0};
        double s3[9] = {1.0, 0.0, 2.0, 3.0, 0.0, 1.0, -1.0, 0.0, 5.0}, bs3[3] = {1, 2, 3};
        double s4[16], bs4[4] = {1, 2, 3, 4};
        memcpy(s4, a0, sizeof s4);
        for (j = 0; j < 4; ++j)
            s4[3 * 4 + j] = s4[1 * 4 + j]; /* row 4 = row 2 */
        rc = ssi_lu_solve(2, s2, bs2);
        CHECK(rc == SSI_ESINGULAR, "singular 2x2 returned %s", ssi_strerror(rc));
        rc = ssi_lu_solve(3, s3, bs3);
        CHECK(rc == SSI_ESINGULAR, "zero-column 3x3 returned %s", ssi_strerror(rc));
        rc = ssi_lu_solve(4, s4, bs4);
        CHECK(rc == SSI_ESINGULAR, "repeated-row 4x4 returned %s", ssi_strerror(rc));
    }
}

/* ---- Richart-Hall-Woods foundation -------------------------------------- */
/* The foundation constants of derive/models/rhw.inc, as ssi_constants hands
 * them over from the model file, against the closed forms of eq. (28) with
 * R = 1, rho = 1/(pi h1 density_ratio) and Vs = chi h1/(2 pi) (Table 1). */
static void test_foundation(void)
{
    static const double nus[] = {0.0, 0.25, 0.33, 0.45, 0.49};
    double worst_exact = 0.0, worst_rhw = 0.0;
    int i, rc;

    for (i = 0; i < (int)(sizeof nus / sizeof nus[0]); ++i) {
        ssi_inputs in;
        ssi_real p[SSI_NP];
        double nu, rho, vs, g, cv_exact, cv_rhw;

        ssi_inputs_default(&in);
        in.nu = nus[i];
        in.h_ratio = 2.5;
        in.chi = 37.0;
        in.density_ratio = 0.21;
        nu = in.nu;
        rho = 1.0 / (M_PI * in.h_ratio * in.density_ratio);
        vs = in.chi * in.h_ratio / (2.0 * M_PI);
        g = rho * vs * vs;
        rc = ssi_constants(&ssi_model_paper, &in, p);
        CHECK(rc == SSI_SUCCESS, "constants nu=%g: %s", nu, ssi_strerror(rc));
        CHECK(close_rel(p[SSI_P_KV], 32.0 * (1.0 - nu) * g / (7.0 - 8.0 * nu), 1e-14),
              "Kv nu=%g: %.17g", nu, p[SSI_P_KV]);
        CHECK(close_rel(p[SSI_P_KPHI], 8.0 * g / (3.0 * (1.0 - nu)), 1e-14),
              "Kphi nu=%g: %.17g vs %.17g", nu, p[SSI_P_KPHI], 8.0 * g / (3.0 * (1.0 - nu)));
        CHECK(close_rel(p[SSI_P_KTHETA], 16.0 * g / 3.0, 1e-14), "Ktheta nu=%g: %.17g", nu,
              p[SSI_P_KTHETA]);
        /*
         * Cv: with D_v = 0.288/sqrt(B_v) and C_v = 2 D_v sqrt(K_v M1) the
         * dashpot is exactly 0.576 * 32 (1-nu) rho Vs / (7-8nu) =
         * 18.432 (1-nu) rho Vs/(7-8nu) (R = 1) -- checked to round-off.
         * Richart-Hall-Woods print this closed form rounded to three
         * figures, 18.4 (1-nu) rho Vs/(7-8nu); it is checked to that
         * rounding (|18.432/18.4 - 1| = 1.7e-3 <= 0.05/18.4 = 2.7e-3).
         */
        cv_exact = 0.576 * 32.0 * (1.0 - nu) * rho * vs / (7.0 - 8.0 * nu);
        cv_rhw = 18.4 * (1.0 - nu) * rho * vs / (7.0 - 8.0 * nu);
        worst_exact = fmax(worst_exact, fabs(p[SSI_P_CV] / cv_exact - 1.0));
        worst_rhw = fmax(worst_rhw, fabs(p[SSI_P_CV] / cv_rhw - 1.0));
        CHECK(close_rel(p[SSI_P_CV], cv_exact, 1e-14), "Cv nu=%g: %.17g vs %.17g", nu,
              p[SSI_P_CV], cv_exact);
        CHECK(fabs(p[SSI_P_CV] / cv_rhw - 1.0) <= 0.05 / 18.4,
              "Cv nu=%g: %.17g vs RHW 18.4 form %.17g", nu, p[SSI_P_CV], cv_rhw);
        CHECK(p[SSI_P_CPHI] > 0.0 && p[SSI_P_CTHETA] > 0.0 && isfinite(p[SSI_P_CPHI]) &&
                  isfinite(p[SSI_P_CTHETA]),
              "Cphi, Ctheta nu=%g: %g %g", nu, p[SSI_P_CPHI], p[SSI_P_CTHETA]);
    }
    printf("RHW Cv: rel. diff. vs 0.576*32 form %.3g (tol 1e-14), vs printed 18.4 form "
           "%.3g (tol %.3g, three-figure rounding)\n", worst_exact, worst_rhw,
           0.05 / 18.4);
}

/* ---- the Table 1 struct against the model files' input tables ------------- */
/* ssi_inputs' names, defaults and ranges must be those of the model files
 * that the built-in variants take their constants from (rotary.model has
 * every one of them): a default or range edited in one place only fails. */
static void test_inputs_match_model_files(void)
{
    const ssi_model_source *src = &ssi_dm_rotary_source;
    ssi_inputs def;
    int id, k, found;

    ssi_inputs_default(&def);
    for (id = 0; id < SSI_IN_COUNT; id++) {
        double lo, hi;
        int lo_c, hi_c;
        const char *name = ssi_input_range(id, &lo, &lo_c, &hi, &hi_c);

        found = 0;
        for (k = 0; k < src->n_in; k++) {
            const ssi_input_spec *s = &src->inputs[k];

            if (strcmp(s->name, name) != 0)
                continue;
            found = 1;
            CHECK(*ssi_inputs_at(&def, id) == s->def, "%s default %.17g vs %s %.17g", name,
                  *ssi_inputs_at(&def, id), src->file, s->def);
            CHECK(lo == s->lo && lo_c == s->lo_closed, "%s lower end", name);
            /* ebar's upper end is another input in the file, checked by
             * ssi_inputs_validate here. */
            CHECK(s->hi_ref >= 0 || (hi == s->hi && hi_c == s->hi_closed), "%s upper end",
                  name);
        }
        CHECK(found, "input %s is not in %s", name, src->file);
    }
    CHECK(src->n_in == SSI_IN_COUNT, "%s has %d inputs, ssi_inputs %d", src->file, src->n_in,
          SSI_IN_COUNT);
}

/* ---- ssi_constants: Table 1 -> p[] ---------------------------------------- */
static void test_constants(void)
{
    const ssi_model *models[3];
    tu_rng rng;
    int im, k, rc;

    models[0] = &ssi_model_paper;
    models[1] = &ssi_model_rotary;
    models[2] = &ssi_model_rigid;
    tu_seed(&rng, UINT64_C(99));
    for (im = 0; im < 3; ++im)
        for (k = 0; k < 50; ++k) {
            const ssi_model *m = models[im];
            ssi_inputs in;
            ssi_real p[SSI_NP];
            double rho, vs, g, eta;
            tu_random_inputs(&rng, &in);
            in.alpha = tu_uniform(&rng, 0.0, 1.0);
            in.ga = tu_uniform(&rng, 0.1, 3.0);
            rc = ssi_constants(m, &in, p);
            CHECK(rc == SSI_SUCCESS, "%s: constants rejected valid inputs", m->name);
            if (rc != SSI_SUCCESS)
                continue;
            /* eq. (27): ebar = eta Oth / (eta + 2) */
            eta = 2.0 * in.ebar / (in.omega_theta - in.ebar);
            CHECK(close_rel(p[SSI_P_ETA], eta, 1e-13) || (eta == 0.0 && p[SSI_P_ETA] == 0.0),
                  "%s: eta %.17g vs %.17g", m->name, p[SSI_P_ETA], eta);
            CHECK(close_rel(p[SSI_P_ETA] * in.omega_theta / (p[SSI_P_ETA] + 2.0), in.ebar,
                            1e-13) || in.ebar == 0.0,
                  "%s: eta does not reproduce ebar", m->name);
            /* rigid.model has no storey height: nothing of rigid reads h1 */
            CHECK(p[SSI_P_H1] == (tu_is(m, "rigid") ? 0.0 : in.h_ratio), "%s: h1", m->name);
            CHECK(close_rel(p[SSI_P_J1], in.gyration_ratio * in.gyration_ratio, 1e-15),
                  "%s: J1 %.17g", m->name, p[SSI_P_J1]);
            if (tu_is(m, "rotary"))
                CHECK(close_rel(p[SSI_P_I1], in.floor_gyration_ratio *
                                                 in.floor_gyration_ratio, 1e-15) ||
                          (in.floor_gyration_ratio == 0.0 && p[SSI_P_I1] == 0.0),
                      "%s: I1 %.17g", m->name, p[SSI_P_I1]);
            CHECK(p[SSI_P_ZETA_X] == in.zeta_x && p[SSI_P_ZETA_THETA] == in.zeta_theta &&
                      p[SSI_P_OMEGA_THETA] == in.omega_theta && p[SSI_P_ALPHA] == in.alpha &&
                      p[SSI_P_GA] == in.ga,
                  "%s: copied constants differ", m->name);
            if (tu_is(m, "rigid"))
                continue;
            /* Table 1: density ratio = M1/(pi R^2 h1 rho), chi = 2 pi Vs/(h1 w_x) */
            rho = 1.0 / (SSI_PI * in.h_ratio * in.density_ratio);
            vs = in.chi * in.h_ratio / (2.0 * SSI_PI);
            g = rho * vs * vs;
            CHECK(close_rel(p[SSI_P_KV], 32.0 * (1.0 - in.nu) * g / (7.0 - 8.0 * in.nu), 1e-13),
                  "%s: Kv %.17g", m->name, p[SSI_P_KV]);
            CHECK(close_rel(p[SSI_P_KPHI], 8.0 * g / (3.0 * (1.0 - in.nu)), 1e-13),
                  "%s: Kphi %.17g", m->name, p[SSI_P_KPHI]);
            CHECK(close_rel(p[SSI_P_KTHETA], 16.0 * g / 3.0, 1e-13), "%s: Ktheta %.17g",
                  m->name, p[SSI_P_KTHETA]);
            CHECK(close_rel(p[SSI_P_CV], 18.432 * (1.0 - in.nu) * rho * vs /
                                             (7.0 - 8.0 * in.nu), 1e-13),
                  "%s: Cv %.17g", m->name, p[SSI_P_CV]);
            CHECK(p[SSI_P_CPHI] > 0.0 && p[SSI_P_CTHETA] > 0.0, "%s: dashpots", m->name);
        }
    /* A constant of p[] that the variant's model file lacks is 0 (I1 in
     * paper, the foundation and h1 in rigid): the variant must not read it.
     * Set to 7 instead, sigma, the residual with J and dF/dOmega and the
     * time-domain right-hand side must not change. */
    for (im = 0; im < 3; ++im) {
        const ssi_model *m = models[im];
        ssi_inputs in;
        ssi_real p[SSI_NP], q[SSI_NP];
        int i, j, absent = 0;

        ssi_inputs_default(&in);
        in.chi = 7.0;
        in.ebar = 0.3;
        rc = ssi_constants(m, &in, p);
        CHECK(rc == SSI_SUCCESS && m->source != NULL, "%s: constants", m->name);
        if (rc != SSI_SUCCESS || m->source == NULL)
            continue;
        memcpy(q, p, sizeof p);
        for (i = 0; i < SSI_NP; ++i) {
            int found = 0;
            for (j = 0; j < m->source->np; ++j)
                if (strcmp(m->param_names[i], m->source->param_names[j]) == 0 ||
                    strcasecmp(m->param_names[i], m->source->param_names[j]) == 0)
                    found = 1;
            if (!found) {
                CHECK(p[i] == 0.0, "%s: %s absent from %s but %g", m->name, m->param_names[i],
                      m->source->file, p[i]);
                q[i] = 7.0;
                absent++;
            }
        }
        {
            double s0[4], s1[4], ds0[4], ds1[4], F0[4], F1[4], J0[16], J1[16], d0[4], d1[4];
            double z[4] = {0.9, -0.4, 0.3, 0.2}, x[SSI_NY_MAX] = {0}, dx0[SSI_NY_MAX],
                   dx1[SSI_NY_MAX], f[2] = {0.3, -0.2};
            m->sigma(0.8, p, s0, ds0);
            m->sigma(0.8, q, s1, ds1);
            m->residual(0.8, z, p, F0, J0, d0);
            m->residual(0.8, z, q, F1, J1, d1);
            CHECK(memcmp(s0, s1, sizeof s0) == 0 && memcmp(ds0, ds1, sizeof ds0) == 0 &&
                      memcmp(F0, F1, sizeof F0) == 0 && memcmp(J0, J1, sizeof J0) == 0 &&
                      memcmp(d0, d1, sizeof d0) == 0,
                  "%s reads a constant its model file lacks", m->name);
            if (m->td_rhs != NULL) {
                for (i = 0; i < m->ny; ++i)
                    x[i] = 0.1 * (i + 1);
                m->td_rhs(x, 0.5, f, p, dx0);
                m->td_rhs(x, 0.5, f, q, dx1);
                CHECK(memcmp(dx0, dx1, sizeof(double) * (size_t)m->ny) == 0,
                      "%s's time domain reads a constant its model file lacks", m->name);
            }
        }
        printf("%s: %d constant(s) of p[] not in %s, none read\n", m->name, absent,
               m->source->file);
    }
    {
        ssi_inputs in;
        ssi_real p[SSI_NP];
        ssi_inputs_default(&in);
        in.nu = NAN;
        CHECK(ssi_constants(&ssi_model_paper, &in, p) == SSI_EBADPARAM,
              "ssi_constants accepted nu = NaN");
    }
}

/* ---- ssi_response / ssi_polar_to_z: eqs. (21)-(23) ------------------------ */
static void test_response(void)
{
    tu_rng rng;
    double worst = 0.0;
    int k;

    tu_seed(&rng, UINT64_C(4242));
    for (k = 0; k < 1000; ++k) {
        double y[4], z[4], z2[4], out[6], a3, a4, e = 0.0;
        int i;
        y[0] = tu_uniform(&rng, 0.0, 5.0);
        y[1] = tu_uniform(&rng, -3.1, 3.1);
        y[2] = tu_uniform(&rng, 0.0, 5.0);
        y[3] = tu_uniform(&rng, -3.1, 3.1);
        ssi_polar_to_z(y, z);
        CHECK(fabs(z[0] - y[0] * cos(y[1])) <= 1e-14 * (1 + y[0]) &&
                  fabs(z[1] - y[0] * sin(y[1])) <= 1e-14 * (1 + y[0]) &&
                  fabs(z[2] - y[2] * cos(y[3])) <= 1e-14 * (1 + y[2]) &&
                  fabs(z[3] - y[2] * sin(y[3])) <= 1e-14 * (1 + y[2]),
              "ssi_polar_to_z does not give A cos Phi, A sin Phi");
        ssi_response(&ssi_model_paper, 0, z, out);
        ssi_polar_to_z(out, z2);
        /* eq. (23a, b), compared as squares: sqrt of the cancelling sum
         * would itself lose half the digits when A3 or A4 ~ 0 */
        a3 = y[0] * y[0] + y[2] * y[2] + 2 * y[0] * y[2] * cos(y[1] - y[3]);
        a4 = y[0] * y[0] + y[2] * y[2] - 2 * y[0] * y[2] * cos(y[1] - y[3]);
        e = fmax(e, fabs(out[0] - y[0]));
        e = fmax(e, fabs(out[2] - y[2]));
        e = fmax(e, fabs(remainder(out[1] - y[1], 2.0 * SSI_PI)) * y[0]);
        e = fmax(e, fabs(remainder(out[3] - y[3], 2.0 * SSI_PI)) * y[2]);
        e = fmax(e, fabs(out[4] * out[4] - a3) / 10.0);
        e = fmax(e, fabs(out[5] * out[5] - a4) / 10.0);
        for (i = 0; i < 4; ++i)
            e = fmax(e, fabs(z2[i] - z[i]));
        worst = fmax(worst, e / 10.0);
    }
    /* Values (A, A*Phi, A^2/10) are <= 10: errors measured absolutely
     * relative to that scale.  Round-off of cos/sin/atan2/hypot and of the
     * squares is a few ulps, ~1e-15; 1e-13 leaves 1e2 of margin. */
    CHECK(worst <= 1e-13, "ssi_response/ssi_polar_to_z worst %.3g", worst);
    printf("ssi_response vs eqs. (21)-(23): worst abs err / 10 = %.3g (tol 1e-13)\n", worst);
}

/* ---- Newton error paths and the INIT / ITERATE / TEST interface --------- */
static void test_newton(void)
{
    ssi_inputs in;
    ssi_real p[SSI_NP];
    double z[4], z2[4];
    int rc, iters = -1, k;
    ssi_newton s;

    ssi_inputs_default(&in);
    rc = ssi_constants(&ssi_model_paper, &in, p);
    CHECK(rc == SSI_SUCCESS, "constants");

    /* NaN start: must not report success */
    z[0] = NAN; z[1] = z[2] = z[3] = 0.0;
    rc = ssi_newton_solve(&ssi_model_paper, p, 1.0, z, 1e-12, 20, &iters);
    CHECK(rc != SSI_SUCCESS && rc != SSI_CONTINUE, "NaN start returned %s",
          ssi_strerror(rc));

    /* One iteration from z = 0 near resonance cannot meet 1e-12 */
    for (k = 0; k < 4; ++k)
        z[k] = 0.0;
    rc = ssi_newton_solve(&ssi_model_paper, p, 1.0, z, 1e-12, 1, &iters);
    CHECK(rc == SSI_EMAXITER && iters == 1, "max_iter = 1 returned %s, iters %d",
          ssi_strerror(rc), iters);

    /* The stepwise interface reaches the same point as ssi_newton_solve. */
    rc = ssi_linear_guess(&ssi_model_paper, p, 0.8, z);
    CHECK(rc == SSI_SUCCESS, "linear guess");
    memcpy(z2, z, sizeof z);
    rc = ssi_newton_init(&s, &ssi_model_paper, p, 0.8, z);
    CHECK(rc == SSI_SUCCESS, "newton_init: %s", ssi_strerror(rc));
    for (k = 0; k < 50 && ssi_newton_test(&s, 1e-12) == SSI_CONTINUE; ++k) {
        rc = ssi_newton_iterate(&s);
        if (rc != SSI_SUCCESS)
            break;
    }
    CHECK(ssi_newton_test(&s, 1e-12) == SSI_SUCCESS && s.fnorm <= 1e-12,
          "stepwise Newton did not converge: fnorm %.3g, rc %s", s.fnorm, ssi_strerror(rc));
    rc = ssi_newton_solve(&ssi_model_paper, p, 0.8, z2, 1e-12, 50, &iters);
    CHECK(rc == SSI_SUCCESS, "solve: %s", ssi_strerror(rc));
    {
        double d = 0.0;
        for (k = 0; k < 4; ++k)
            d = fmax(d, fabs(s.z[k] - z2[k]));
        /* both stop within 1e-12 of F = 0 on the same branch; |J^-1| ~ 10 */
        CHECK(d <= 1e-9, "stepwise and solve differ by %.3g", d);
        CHECK(s.iter == iters, "stepwise took %d iterations, solve %d", s.iter, iters);
    }
}

/* ssi_linear_guess is the alpha = 1 (linear) solution: the linear model's
 * residual vanishes there to rounding, and Newton on the linear model
 * from it stays put, for every built-in variant at inputs and frequencies
 * away from the defaults (alpha itself is set to 1 by the guess, whatever
 * the inputs say). */
static void test_linear_guess(void)
{
    static const double ws[] = {0.37, 0.93, 1.61};
    int k, i, j;

    for (k = 0; k < ssi_model_count; ++k) {
        const ssi_model *m = ssi_models[k];
        ssi_inputs in;
        ssi_real p[SSI_NP], pl[SSI_NP];
        double z[4], z1[4], F[4], J[16];
        int rc, iters;

        if (!ssi_model_is_builtin(m))
            continue;
        ssi_inputs_default(&in);
        in.chi = 7.0;
        in.h_ratio = 2.3;
        in.ebar = 0.31;
        in.alpha = 0.05;
        in.omega_theta = 1.2;
        if (ssi_constants(m, &in, p) != SSI_SUCCESS) {
            CHECK(0, "%s: constants", m->name);
            continue;
        }
        memcpy(pl, p, sizeof pl);
        pl[SSI_P_ALPHA] = 1.0;
        for (j = 0; j < 3; ++j) {
            double fs = 0.0, r = 0.0, d = 0.0;

            rc = ssi_linear_guess(m, p, ws[j], z);
            CHECK(rc == SSI_SUCCESS, "%s: linear guess at %g: %s", m->name, ws[j],
                  ssi_strerror(rc));
            m->residual(ws[j], z, pl, F, J, 0);
            for (i = 0; i < 4; ++i) {
                r = fmax(r, fabs(F[i]));
                fs = fmax(fs, fabs(z[i]));
            }
            /* the residual's terms are O(|J| |z|): rounding of a few eps */
            CHECK(r <= 1e-12 * (1.0 + fs), "%s: linear residual %.3g at the guess (W = %g)",
                  m->name, r, ws[j]);
            memcpy(z1, z, sizeof z1);
            rc = ssi_newton_solve(m, pl, ws[j], z1, 1e-13, 20, &iters);
            for (i = 0; i < 4; ++i)
                d = fmax(d, fabs(z1[i] - z[i]));
            CHECK(rc == SSI_SUCCESS && d <= 1e-11 * (1.0 + fs),
                  "%s: Newton on the linear model moved the guess by %.3g (W = %g)", m->name, d,
                  ws[j]);
        }
    }
}

/* Built-in variants are told apart by their parameter table, not by np:
 * every declared model (whatever its np) and the Duffing model are not. */
static void test_is_builtin(void)
{
    int k;

    for (k = 0; k < ssi_model_count; ++k)
        CHECK(ssi_model_is_builtin(ssi_models[k]) == (ssi_models[k]->nsigma == 4),
              "%s: is_builtin", ssi_models[k]->name);
    for (k = 0; k < ssi_dmodel_count; ++k)
        CHECK(!ssi_model_is_builtin(&ssi_dmodels[k]->base), "declared %s taken as built-in",
              ssi_dmodels[k]->base.name);
    CHECK(!ssi_model_is_builtin(&ssi_model_duffing) && !ssi_model_is_builtin(NULL),
          "duffing or NULL taken as built-in");
}

int main(void)
{
    gsl_set_error_handler_off();
    test_strerror();
    test_inputs();
    test_registry();
    test_is_builtin();
    test_lu();
    test_inputs_at();
    test_foundation();
    test_inputs_match_model_files();
    test_constants();
    test_response();
    test_newton();
    test_linear_guess();
    return tu_finish("test_core", failures);
}
