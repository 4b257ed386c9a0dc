/* examples/plots.c - the paper's figures as SVG + CSV, written by aeroel itself.
 *
 *   plots FIG[,FIG...] OUTDIR [--wings DIR]
 *
 * FIG (Sina, Farsadi & Haddadpour 2013; the Table 5 wing, CAS, a = -0.4
 * unless said otherwise):
 *   fig3   first four natural frequencies versus ply angle 0..90 deg
 *   fig5   instability Mach number versus ply angle -90..90 deg in 1 deg steps
 *          (Lambda = 0), compressible and incompressible aerodynamics
 *   fig6   instability frequency versus ply angle (as fig5)
 *   fig13  V-g (Re(lambda) = sigma, 1/s) and V-omega of theta = -70 deg,
 *          a = -0.45 (table5_m70_a045.ini), the flutter point marked
 *   fig14  instability Mach number versus sweep -45..45 deg (2.5 deg steps),
 *          theta = -20, -30
 *   fig15  instability frequency versus sweep (as fig14)
 *   loads  the four strip transfer functions against the reduced frequency
 *          k = 0.01..2 at M = 0.3, 0.5, 0.7 (axis a = -0.4): the exact
 *          oscillating airfoil (aeroel_possio, lines) and the finite-state
 *          model (aeroel_strip_response, markers)
 *   flutter_mode  the flutter mode shape (the critical eigenvector along the
 *          span: v0 and b phi, real and imaginary parts) of the Goland wing
 *          (goland.ini) and of the Fig. 13 wing
 * writes OUTDIR/FIG.svg and OUTDIR/FIG.csv for each FIG of the comma-separated
 * list; fig5,fig6 (and fig14,fig15) compute their instabilities once. The
 * wings are read from DIR (default examples/wings): table5.ini, modified in
 * memory per point, table5_m70_a045.ini and goland.ini.
 * The compressible curves are drawn when the build has the compressible
 * indicial functions.
 */
#ifndef AEROEL_SEPARATE_IMPL   /* make links one shared build of it (build/aeroel-impl.o) */
#define AEROEL_IMPLEMENTATION
#endif
#include "aeroel.h"
#include "aeroel_cli.h"

static const char *wdir = "examples/wings";

static int load(const char *name, cli_wing *w)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", wdir, name);
    return cli_load(w, path, -1);
}

typedef struct point { double mach, freq; int type; char code[4]; } point;

/* The wing w at each point of a sweep (aeroel_sweep's callback): ply angle
   theta and sweep, one of them the swept parameter */
typedef struct sweep_wing {
    cli_wing *w;
    int model, vs_sweep;
    double theta;               /* the ply angle when vs_sweep */
    int have;
    cli_model m;
    aeroel_aeroelastic ae;
} sweep_wing;

static void sweep_wing_free(sweep_wing *u)
{
    if (!u->have) return;
    aeroel_aeroelastic_free(&u->ae);
    cli_model_free(&u->m);
    u->have = 0;
}

static int sweep_build(void *user, int k, double x, aeroel_aeroelastic **ae, aeroel_flow *flow)
{
    sweep_wing *u = (sweep_wing *)user;
    int s;
    (void)k;
    sweep_wing_free(u);
    u->w->plies[0] = u->vs_sweep ? u->theta : x;
    u->w->nplies = 1;
    u->w->val[K_SWEEP] = u->vs_sweep ? x : 0.0;
    u->w->set[K_SWEEP] = 1;
    if (cli_build(u->w, u->model, &u->m)) return 1;
    if ((s = aeroel_aeroelastic_init(&u->ae, &u->m.st, &u->m.wing)) != AEROEL_OK) {
        fprintf(stderr, "plots: %s\n", aeroel_strerror(s));
        cli_model_free(&u->m);
        return 1;
    }
    u->have = 1;
    *ae = &u->ae;
    flow->density = u->m.density;
    flow->speed_of_sound = u->m.speed_of_sound;
    return 0;
}

/* the first instability of the wing w at np ply angles (or sweeps) x, by
   aeroel_sweep: each point followed from the last on the rational
   eigenproblem, a full search every 10th point and wherever that declines
   (equal to the independent search at every point: tests/test_sweep.c) */
static int instabilities(cli_wing *w, int vs_sweep, double theta, int model, int np, const double *x, point *p)
{
    sweep_wing u;
    aeroel_sweep_options o = aeroel_sweep_options_default();
    aeroel_search sr = aeroel_search_default();
    aeroel_sweep_point *pt = (aeroel_sweep_point *)malloc(sizeof *pt * (size_t)np);
    aeroel_error e;
    int i, s;
    if (!pt) return 1;
    memset(pt, 0, sizeof *pt * (size_t)np);      /* AEROEL_SWEEP_NOT_RUN */
    memset(&u, 0, sizeof u);
    u.w = w; u.model = model; u.vs_sweep = vs_sweep; u.theta = theta;
    sr.mach_from = 0.05;
    sr.mach_to = model == AEROEL_AERO_COMPRESSIBLE ? CLI_MACH_MAX : 0.95;
    sr.step = 0.05;
    o.build = sweep_build; o.user = &u; o.search = &sr;
    s = aeroel_sweep(&o, np, x, pt, &e);
    sweep_wing_free(&u);
    if (s > 0) { free(pt); return 1; }        /* the wing could not be built */
    if (s != AEROEL_OK) fprintf(stderr, "plots: %s\n", e.message);   /* the points before it stand */
    for (i = 0; i < np; i++) {
        p[i].mach = p[i].freq = NAN;
        p[i].type = -1;
        strcpy(p[i].code, "-");
        if (pt[i].found == AEROEL_SWEEP_NOT_RUN) continue;
        p[i].type = pt[i].res.type;
        snprintf(p[i].code, sizeof p[i].code, "%s", pt[i].res.code);
        if (pt[i].res.type != AEROEL_STABLE) { p[i].mach = pt[i].res.mach; p[i].freq = pt[i].res.frequency; }
    }
    free(pt);
    return 0;
}

static FILE *out(const char *dir, const char *fig, const char *ext)
{
    char path[1024];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s.%s", dir, fig, ext);
    f = fopen(path, "w");
    if (!f) fprintf(stderr, "plots: cannot write %s\n", path);
    return f;
}

static int fig3(const char *dir)
{
    cli_wing w;
    double th[19], om[19][4];
    cli_series s[4];
    const char *nm[4] = {"omega 1", "omega 2", "omega 3", "omega 4"};
    FILE *c, *g;
    int i, k;
    if (load("table5.ini", &w)) return 1;
    if (!(c = out(dir, "fig3", "csv"))) return 1;
    fprintf(c, "ply_angle_deg,omega1_rad_s,omega2_rad_s,omega3_rad_s,omega4_rad_s,type1,type2,type3,type4\n");
    for (i = 0; i < 19; i++) {
        cli_model m;
        aeroel_modes md;
        th[i] = 5.0 * i;
        w.plies[0] = th[i];
        if (cli_build(&w, AEROEL_AERO_NONE, &m) || aeroel_modes_compute(&m.st, &md) != AEROEL_OK) { fclose(c); return 1; }
        fprintf(c, "%g", th[i]);
        for (k = 0; k < 4; k++) { om[i][k] = md.omega[k]; fprintf(c, ",%.6g", md.omega[k]); }
        for (k = 0; k < 4; k++) fprintf(c, ",%s", aeroel_mode_name(md.type[k]));
        fprintf(c, "\n");
        aeroel_modes_free(&md);
        cli_model_free(&m);
    }
    fclose(c);
    memset(s, 0, sizeof s);
    for (k = 0; k < 4; k++) { s[k].name = nm[k]; s[k].n = 19; s[k].x = th; s[k].y = &om[0][k]; s[k].stride = 4; s[k].dots = 2; }
    if (!(g = out(dir, "fig3", "svg"))) return 1;
    cli_svg_begin(g, 700, 480);
    cli_svg_panel(g, 0, 0, 700, 480, "Fig. 3: natural frequencies vs ply angle (Table 5 wing, CAS)",
                  "ply angle theta (deg)", "frequency (rad/s)", 4, s, 0.0, NAN, NAN);
    cli_svg_end(g);
    return fclose(g) != 0;
}

/* fig5/6 (versus ply angle) and fig14/15 (versus sweep): the two figures of a
   pair plot the Mach number and the frequency of the same instabilities, so
   one pass computes both; want[0] asks for the Mach figure (fig5, fig14),
   want[1] for the frequency figure (fig6, fig15). Each gets its CSV (the
   same rows) and its SVG. */
static int sweep_fig(const char *dir, int vs_sweep, const int want[2])
{
    static const char *const figs[2][2] = {{"fig5", "fig6"}, {"fig14", "fig15"}};
    cli_wing w;
    enum { NP = 181 };               /* 181 ply angles (1 deg), 37 sweeps (2.5 deg) */
    double x[NP], y[2][4][2][NP];  /* [Mach/frequency][curve][flutter/divergence][point] */
    double zero[NP];               /* 0 where a curve diverges (the frequency figures) */
    point pts[4][NP];
    int np = vs_sweep ? 37 : 181;
    cli_series s[8];
    char names[8][64];
    int models[2], nm = 0, nc, i, c, j, ns, freq, pos;
    double thetas[2] = {-20.0, -30.0};
    FILE *csv[2] = {NULL, NULL}, *g;
    if (load("table5.ini", &w)) return 1;
    w.val[K_A] = -0.4;
    models[nm++] = AEROEL_AERO_INCOMPRESSIBLE;
    if (cli_compressible_available()) models[nm++] = AEROEL_AERO_COMPRESSIBLE;
    nc = vs_sweep ? 2 * nm : nm;
    for (freq = 0; freq < 2; freq++) {
        if (!want[freq]) continue;
        if (!(csv[freq] = out(dir, figs[vs_sweep][freq], "csv"))) {
            if (csv[0]) fclose(csv[0]);
            return 1;
        }
        fprintf(csv[freq], "x_%s,curve,aero,ply_angle_deg,sweep_deg,type,mode,mach,speed_m_s,frequency_rad_s\n",
                vs_sweep ? "sweep_deg" : "ply_angle_deg");
    }
    for (i = 0; i < np; i++) x[i] = vs_sweep ? -45.0 + 2.5 * i : -90.0 + 1.0 * i;
    for (c = 0; c < nc; c++) {
        int model = models[vs_sweep ? c % nm : c];
        if (instabilities(&w, vs_sweep, vs_sweep ? thetas[c / nm] : 0.0, model, np, x, pts[c])) {
            for (freq = 0; freq < 2; freq++) if (csv[freq]) fclose(csv[freq]);
            return 1;
        }
    }
    for (i = 0; i < np; i++) {
        for (c = 0; c < nc; c++) {
            int model = models[vs_sweep ? c % nm : c];
            double th = vs_sweep ? thetas[c / nm] : x[i], sw = vs_sweep ? x[i] : 0.0;
            const point *p = &pts[c][i];
            y[0][c][0][i] = y[0][c][1][i] = y[1][c][0][i] = y[1][c][1][i] = NAN;
            if (p->type == AEROEL_FLUTTER || p->type == AEROEL_DIVERGENCE) {
                y[0][c][p->type == AEROEL_DIVERGENCE][i] = p->mach;
                /* divergence: the zero-frequency instability (the paper's
                   Fig. 6 and 15 plot it so, on the x range of Fig. 5, 14) */
                y[1][c][p->type == AEROEL_DIVERGENCE][i] = p->type == AEROEL_DIVERGENCE ? 0.0 : p->freq;
            }
            for (freq = 0; freq < 2; freq++)
                if (csv[freq])
                    fprintf(csv[freq], "%g,%d,%s,%g,%g,%s,%s,%.6g,%.6g,%.6g\n", x[i], c + 1, cli_aero_name(model),
                            th, sw, p->type == AEROEL_FLUTTER ? "flutter" : p->type == AEROEL_DIVERGENCE ? "divergence" : "none",
                            p->code, p->mach, p->mach * CLI_DEFAULT_SOUND, p->freq);
        }
    }
    for (freq = 0; freq < 2; freq++)
        if (csv[freq]) fclose(csv[freq]);
    for (freq = 0; freq < 2; freq++) {
        const char *fig = figs[vs_sweep][freq];
        if (!want[freq]) continue;
        memset(s, 0, sizeof s);
        ns = 0;
        pos = 0;
        for (c = 0; c < nc; c++)
            for (j = 0; j < 2; j++) {
                int model = models[vs_sweep ? c % nm : c], any = 0, k;
                for (k = 0; k < np; k++) if (y[freq][c][j][k] == y[freq][c][j][k]) any = 1;
                if (!any) continue;
                pos++;              /* the Mach figure's position: the same colour in both */
                if (freq && j == 1) continue;   /* divergence: one series below */
                if (vs_sweep)
                    snprintf(names[ns], sizeof names[ns], "theta %g, %s, %s", thetas[c / nm], cli_aero_name(model),
                             j ? "divergence" : "flutter");
                else
                    snprintf(names[ns], sizeof names[ns], "%s, %s", cli_aero_name(model), j ? "divergence" : "flutter");
                s[ns].name = names[ns];
                s[ns].n = np;
                s[ns].x = x;
                s[ns].y = y[freq][c][j];
                s[ns].stride = 1;
                s[ns].dots = 2;
                s[ns].colour = pos;
                ns++;
            }
        if (freq) {   /* divergence, of any curve, at zero frequency: one series */
            int any = 0, k;
            for (k = 0; k < np; k++) {
                zero[k] = NAN;
                for (c = 0; c < nc; c++)
                    if (y[1][c][1][k] == y[1][c][1][k]) zero[k] = 0.0;
                if (zero[k] == 0.0) any = 1;
            }
            if (any) {
                s[ns].name = "divergence (zero frequency)";
                s[ns].n = np; s[ns].x = x; s[ns].y = zero; s[ns].stride = 1; s[ns].dots = 2;
                s[ns].colour = 9;
                ns++;
            }
        }
        if (!(g = out(dir, fig, "svg"))) return 1;
        cli_svg_begin(g, 760, 500);
        {
            char title[160];
            snprintf(title, sizeof title, "%s: instability %s vs %s (Table 5 wing, a = -0.4%s)",
                     !strcmp(fig, "fig5") ? "Fig. 5" : !strcmp(fig, "fig6") ? "Fig. 6" : !strcmp(fig, "fig14") ? "Fig. 14" : "Fig. 15",
                     freq ? "frequency" : "Mach number", vs_sweep ? "sweep" : "ply angle", vs_sweep ? "" : ", sweep 0");
            cli_svg_panel(g, 0, 0, 760, 500, title, vs_sweep ? "sweep angle Lambda (deg, positive aft)" : "ply angle theta (deg)",
                          freq ? "instability frequency (rad/s)" : "instability Mach number", ns, s, 0.0, NAN, NAN);
        }
        cli_svg_end(g);
        if (fclose(g) != 0) return 1;
    }
    return 0;
}

/* the first instability of the wing of an m built from a file, with the
   search of instabilities() */
static int first_instability(const cli_model *m, aeroel_aeroelastic *ae, aeroel_instability *r)
{
    aeroel_search sr;
    aeroel_flow air = cli_air(m->density, m->speed_of_sound);
    memset(&sr, 0, sizeof sr);
    sr.mach_from = 0.05;
    sr.mach_to = m->wing.model == AEROEL_AERO_COMPRESSIBLE ? CLI_MACH_MAX : 0.95;
    sr.step = 0.05;
    return aeroel_stability(ae, &air, &sr, r);
}

/* Fig. 13: the real part of the eigenvalues (the paper's quantity, sigma in
   1/s, > 0 unstable) and their frequency against the speed, the branches
   named by their natural mode (B1, T1, ... by strain energy), the flutter
   point of aeroel_stability marked. The most damped branch, far below the
   others (to about -150 1/s), leaves the V-g panel at its bottom: its whole
   range is in the CSV. */
static int fig13(const char *dir)
{
    cli_wing w;
    cli_model m;
    aeroel_aeroelastic ae;
    aeroel_modes md;
    aeroel_instability r;
    aeroel_flow air;
    enum { NM = 60, NK = 4 };
    double mach[NM], spd[NM], sig[NM * NK], om[NM * NK], lo[NK], ymin, fx[1], fy[1], fw[1];
    cli_series s[NK + 1];
    char names[NK + 1][64];
    const char *legend[NK + 1];
    FILE *c, *g;
    int i, k, st, count[3] = {0, 0, 0}, ns = NK, kmin = 0;
    int model = cli_compressible_available() ? AEROEL_AERO_COMPRESSIBLE : AEROEL_AERO_INCOMPRESSIBLE;
    if (load("table5_m70_a045.ini", &w) || cli_build(&w, model, &m)) return 1;
    if (aeroel_aeroelastic_init(&ae, &m.st, &m.wing) != AEROEL_OK) { cli_model_free(&m); return 1; }
    for (i = 0; i < NM; i++) { mach[i] = 0.05 + 0.75 * i / (NM - 1); spd[i] = mach[i] * m.speed_of_sound; }
    air = cli_air(m.density, m.speed_of_sound);
    st = aeroel_vg(&ae, &air, NM, mach, NK, sig, om);
    if (st == AEROEL_OK) st = first_instability(&m, &ae, &r);
    if (st == AEROEL_OK) st = aeroel_modes_compute(&m.st, &md);
    aeroel_aeroelastic_free(&ae);
    if (st != AEROEL_OK) { cli_model_free(&m); fprintf(stderr, "plots: fig13: %s\n", aeroel_strerror(st)); return 1; }
    for (k = 0; k < NK; k++) {
        int t = md.type[k];
        if (t >= 0 && t <= 2) snprintf(names[k], sizeof names[k], "%c%d", "BTS"[t], ++count[t]);
        else snprintf(names[k], sizeof names[k], "mode %d", k + 1);
    }
    aeroel_modes_free(&md);
    cli_model_free(&m);
    if (!(c = out(dir, "fig13", "csv"))) return 1;
    fprintf(c, "mach,speed,mode,branch,sigma,omega_rad_s,zeta\n");
    for (i = 0; i < NM; i++)
        for (k = 0; k < NK; k++) {
            double a = sig[i * NK + k], b = om[i * NK + k], rr = sqrt(a * a + b * b);
            fprintf(c, "%.6g,%.6g,%d,%s,%.6g,%.6g,%.6g\n", mach[i], spd[i], k + 1, names[k], a, b, rr > 0 ? -a / rr : 0.0);
        }
    fclose(c);
    /* the V-g range: the data of every branch but the most damped one */
    for (k = 0; k < NK; k++) {
        lo[k] = INFINITY;
        for (i = 0; i < NM; i++) if (sig[i * NK + k] < lo[k]) lo[k] = sig[i * NK + k];
        if (lo[k] < lo[kmin]) kmin = k;
    }
    ymin = 0.0;
    for (k = 0; k < NK; k++) if (k != kmin && 1.25 * lo[k] < ymin) ymin = 1.25 * lo[k];
    if (!(g = out(dir, "fig13", "svg"))) return 1;
    memset(s, 0, sizeof s);
    for (k = 0; k < NK; k++) {
        legend[k] = names[k];
        s[k].name = ""; s[k].n = NM; s[k].x = spd; s[k].y = sig + k; s[k].stride = NK; s[k].dots = 0;
    }
    if (r.type == AEROEL_FLUTTER) {
        fx[0] = r.speed; fy[0] = 0.0; fw[0] = r.frequency;
        snprintf(names[NK], sizeof names[NK], "flutter (%s), U = %.4g m/s, omega = %.4g rad/s", r.code, r.speed,
                 r.frequency);
        legend[NK] = names[NK];
        s[NK].name = ""; s[NK].n = 1; s[NK].x = fx; s[NK].y = fy; s[NK].stride = 1; s[NK].dots = 3; s[NK].colour = 10;
        ns++;
    }
    cli_svg_begin(g, 1000, 510);
    {
        char t[128];
        snprintf(t, sizeof t, "Fig. 13: damping, theta = -70, a = -0.45 (%s)", cli_aero_name(model));
        cli_svg_panel(g, 0, 0, 500, 480, t, "speed U (m/s)", "Re(lambda) = sigma (1/s), > 0 unstable", ns, s,
                      ymin, NAN, 0.0);
    }
    for (k = 0; k < NK; k++) s[k].y = om + k;
    if (ns > NK) s[NK].y = fw;
    cli_svg_panel(g, 500, 0, 500, 480, "Fig. 13: frequency", "speed U (m/s)", "Im(lambda) = omega (rad/s)", ns, s, 0.0, NAN,
                  NAN);
    cli_svg_legend_row(g, 70.0, 500.0, 600.0, ns, s, legend);
    if (lo[kmin] < ymin)
        fprintf(g, "<text x=\"985\" y=\"500\" text-anchor=\"end\">%s leaves the V-g panel (down to %.4g 1/s)</text>\n",
                names[kmin], lo[kmin]);
    cli_svg_end(g);
    return fclose(g) != 0;
}

/* the flutter mode shapes of the Goland wing (its file: incompressible, 2-D
   slope) and of the paper's Fig. 13 wing */
static int flutter_mode(const char *dir)
{
    static const char *const files[2] = {"goland.ini", "table5_m70_a045.ini"};
    static const char *const label[2] = {"Goland wing", "Fig. 13 wing"};
    enum { NZ = 41 };
    double z[2][NZ], y[2][NZ * 6], b[2];
    char title[2][160];
    FILE *c, *g;
    int w, i;
    for (w = 0; w < 2; w++) {
        cli_wing wg;
        cli_model m;
        aeroel_aeroelastic ae;
        aeroel_instability r;
        int model = -1, st;
        if (w == 1 && !cli_compressible_available()) model = AEROEL_AERO_INCOMPRESSIBLE;
        if (load(files[w], &wg) || cli_build(&wg, model, &m)) return 1;
        if (aeroel_aeroelastic_init(&ae, &m.st, &m.wing) != AEROEL_OK) { cli_model_free(&m); return 1; }
        st = first_instability(&m, &ae, &r);
        if (st == AEROEL_OK) st = cli_critical_shape(&ae, &m, &r, NZ, z[w], y[w]);
        b[w] = m.wing.semichord;
        snprintf(title[w], sizeof title[w], "%s: %s %s, %.4g m/s, %.4g rad/s", label[w], r.code,
                 r.type == AEROEL_DIVERGENCE ? "divergence" : "flutter", r.speed, r.frequency);
        aeroel_aeroelastic_free(&ae);
        cli_model_free(&m);
        if (st != AEROEL_OK) { fprintf(stderr, "plots: flutter_mode: %s: %s\n", files[w], aeroel_strerror(st)); return 1; }
    }
    if (!(c = out(dir, "flutter_mode", "csv"))) return 1;
    fprintf(c, "wing,z_m,v0_re,v0_im,phi_re,phi_im,thetax_re,thetax_im\n");
    for (w = 0; w < 2; w++)
        for (i = 0; i < NZ; i++) {
            const double *r6 = y[w] + (size_t)6 * (size_t)i;
            fprintf(c, "%s,%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", files[w], z[w][i], r6[0], r6[1], r6[2], r6[3],
                    r6[4], r6[5]);
        }
    fclose(c);
    if (!(g = out(dir, "flutter_mode", "svg"))) return 1;
    cli_svg_begin(g, 1100, 505);
    for (w = 0; w < 2; w++) cli_svg_shape_panel(g, 550.0 * w, 0, 550, 480, title[w], NZ, z[w], y[w], b[w]);
    fprintf(g, "<text x=\"550\" y=\"497\" text-anchor=\"middle\">the critical eigenvector at the flutter point "
               "(aeroel_critical_mode), the tip value of v0 or b phi, whichever is larger, scaled to 1</text>\n");
    cli_svg_end(g);
    return fclose(g) != 0;
}

/* the strip transfer functions, exact and finite-state */
static int loads(const char *dir)
{
    enum { NK = 41, NMACH = 3 };
    static const double machs[NMACH] = {0.3, 0.5, 0.7};
    static const char *const tf[4] = {"C_L,h (plunge)", "C_L,alpha (pitch)", "C_M,h (plunge)",
                                      "C_M,alpha (pitch)"};
    static const char *const nm[4] = {"Re, finite-state", "Re, exact", "Im, finite-state",
                                      "Im, exact"};
    double k[NK], k4[(NK + 3) / 4], ex[NMACH][4][2][NK], fs[NMACH][4][2][NK], a = -0.4;
    cli_series s[4];
    FILE *c, *g;
    int im, i, j, p;
    if (!(c = out(dir, "loads", "csv"))) return 1;
    fprintf(c, "mach,k,function,exact_re,exact_im,finite_state_re,finite_state_im\n");
    for (im = 0; im < NMACH; im++)
        for (i = 0; i < NK; i++) {
            double q[8], o[8], M = machs[im], qd = 0.5 * M * M;
            aeroel_wing wg;
            aeroel_flow f;
            k[i] = 0.01 + (2.0 - 0.01) * i / (NK - 1);
            memset(&wg, 0, sizeof wg);
            wg.semichord = 1.0; wg.a = a; wg.lift_slope = AEROEL_SLOPE_2D;
            f.density = 1.0; f.speed_of_sound = 1.0; f.mach = M;
            if (aeroel_possio(M, k[i], a, 0, q) != AEROEL_OK || aeroel_strip_response(&wg, 10.0, &f, k[i], o) != AEROEL_OK) {
                fclose(c);
                return 1;
            }
            /* the strip's dimensional loads per unit v0 (= -h b) and phi, as coefficients */
            {
                double fsc[8] = {-o[0] / (2 * qd), -o[1] / (2 * qd), o[4] / (2 * qd), o[5] / (2 * qd),
                                 -o[2] / (4 * qd), -o[3] / (4 * qd), o[6] / (4 * qd), o[7] / (4 * qd)};
                for (j = 0; j < 4; j++)
                    for (p = 0; p < 2; p++) {
                        ex[im][j][p][i] = q[2 * j + p];
                        fs[im][j][p][i] = fsc[2 * j + p];
                    }
            }
            for (j = 0; j < 4; j++)
                fprintf(c, "%g,%.6g,%s,%.8g,%.8g,%.8g,%.8g\n", M, k[i], tf[j], ex[im][j][0][i], ex[im][j][1][i],
                        fs[im][j][0][i], fs[im][j][1][i]);
        }
    fclose(c);
    for (i = 0; i < (NK + 3) / 4; i++) k4[i] = k[(size_t)4 * (size_t)i];
    if (!(g = out(dir, "loads", "svg"))) return 1;
    cli_svg_begin(g, 1400, 1030);
    memset(s, 0, sizeof s);
    for (im = 0; im < NMACH; im++)
        for (j = 0; j < 4; j++) {
            char t[128];
            for (p = 0; p < 4; p++) {   /* markers (every fourth k) first, the exact lines over
                                           them; one legend under all */
                s[p].name = ""; s[p].x = p % 2 == 0 ? k4 : k;
                s[p].n = p % 2 == 0 ? (NK + 3) / 4 : NK;
                s[p].stride = p % 2 == 0 ? 4 : 1;
                s[p].y = p % 2 == 0 ? fs[im][j][p / 2] : ex[im][j][p / 2];
                s[p].dots = p % 2 == 0 ? 1 : 0;
                s[p].colour = p < 2 ? 1 : 2;      /* Re blue, Im red */
            }
            snprintf(t, sizeof t, "M = %.1f: %s", machs[im], tf[j]);
            cli_svg_panel(g, 350.0 * j, 325.0 * im + 5.0, 350, 320, t, "reduced frequency k = w b / U",
                          j < 2 ? "C_L = L / (q 2b)" : "C_M = M / (q 4b^2)", 4, s, NAN, NAN, 0.0);
        }
    cli_svg_legend_row(g, 300.0, 1000.0, 1000.0, 4, s, nm);
    fprintf(g, "<text x=\"700\" y=\"1022\" text-anchor=\"middle\">strip loads about a = -0.4: the exact "
               "oscillating airfoil (aeroel_possio) and aeroel's finite-state model (aeroel_strip_response)</text>\n");
    cli_svg_end(g);
    return fclose(g) != 0;
}

int main(int argc, char **argv)
{
    enum { NFIG = 8 };
    static const char *const names[NFIG] = {"fig3", "fig5", "fig6", "fig13", "fig14", "fig15", "loads",
                                            "flutter_mode"};
    const char *fig, *dir;
    int i, want[NFIG] = {0, 0, 0, 0, 0, 0, 0, 0}, rc = 0;
    if (argc < 3 || !strcmp(argv[1], "--help")) {
        fprintf(argc < 3 ? stderr : stdout, "usage: plots FIG[,FIG...] OUTDIR [--wings DIR]\n"
                "  FIG: fig3|fig5|fig6|fig13|fig14|fig15|loads|flutter_mode; fig5,fig6 and fig14,fig15 share\n"
                "  one computation\n");
        return argc < 3 ? 2 : 0;
    }
    fig = argv[1];
    dir = argv[2];
    for (i = 3; i < argc; i++) {
        if (!strcmp(argv[i], "--wings") && i + 1 < argc) wdir = argv[++i];
        else { fprintf(stderr, "plots: unknown argument '%s'\n", cli_show(argv[i])); return 2; }
    }
    /* the comma-separated list of figures, every name checked before any work */
    while (*fig) {
        size_t n = strcspn(fig, ",");
        int k;
        for (k = 0; k < NFIG; k++)
            if (strlen(names[k]) == n && !strncmp(fig, names[k], n)) break;
        if (k == NFIG) {
            char bad[64];
            snprintf(bad, sizeof bad, "%.*s", (int)(n < 63 ? n : 63), fig);
            fprintf(stderr, "plots: unknown figure '%s'\n", cli_show(bad));
            return 2;
        }
        want[k] = 1;
        fig += n;
        if (*fig == ',') fig++;
    }
    for (i = 0; i < NFIG && !want[i]; i++) continue;
    if (i == NFIG) {
        fprintf(stderr, "plots: no figure named\n");
        return 2;
    }
    if (want[0]) rc |= fig3(dir);
    if (want[1] || want[2]) rc |= sweep_fig(dir, 0, want + 1);
    if (want[3]) rc |= fig13(dir);
    if (want[4] || want[5]) rc |= sweep_fig(dir, 1, want + 4);
    if (want[6]) rc |= loads(dir);
    if (want[7]) rc |= flutter_mode(dir);
    return rc;
}
