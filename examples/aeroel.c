/* examples/aeroel.c - the aeroel command-line driver.
 *
 *   aeroel modes FILE        natural modes (CSV)
 *   aeroel flutter FILE      first instability along the Mach path
 *   aeroel divergence FILE   static divergence
 *   aeroel vg FILE           V-g / V-omega data (CSV, optional SVG)
 *   aeroel response FILE     time response (CSV, optional SVG)
 *
 * Run "aeroel --help" for the wing-file format and the defaults.
 * Build: cc -std=c99 -O2 -Wall -Wextra -pedantic -I. examples/aeroel.c -o build/aeroel -lm
 */
#ifndef AEROEL_SEPARATE_IMPL   /* make links one shared build of it (build/aeroel-impl.o) */
#define AEROEL_IMPLEMENTATION
#endif
#include "aeroel.h"
#include "aeroel_cli.h"

static const char *prog = "aeroel";

static void help_file(FILE *f)
{
    fputs(
        "WING FILE (INI, SI units; '#' or ';' start a comment; keys and choices are\n"
        "case-insensitive; every key not marked optional is required):\n"
        "  [wing]      length     m, along the reference axis\n"
        "              semichord  m, normal to the reference axis (optional with aero = none)\n"
        "              a          reference axis, semichords aft of mid-chord, -1 < a < 1\n"
        "                         (optional with aero = none)\n"
        "              sweep      deg, positive aft (optional, default 0)\n"
        "  [beam]      EI, GJ     N m^2\n"
        "              mass       kg/m\n"
        "              Ialpha     kg m^2/m, about the reference axis\n"
        "              xalpha     CG aft of the reference axis, semichords (optional, default 0)\n"
        "              GA         N, transverse shear (optional; default shear-rigid;\n"
        "                         needs Irot, kg m, rotary inertia)\n"
        "              EGamma     N m^4, warping stiffness (optional; default free warping;\n"
        "                         optional Iwarp, kg m^3)\n"
        "  [box]       width, depth  m, mid-line 2w and 2d\n"
        "              thickness  m, total wall\n"
        "              layup      CAS | CUS (optional, default CAS, as the paper)\n"
        "              plies      angles in deg, outside in, equal thickness (e.g. 45 or 30, -30)\n"
        "  [material]  E1, E2, G12, G13, G23  Pa\n"
        "              nu12       major Poisson ratio, 0 <= nu12 < 1\n"
        "              density    kg/m^3\n"
        "  [flow]      density          kg/m^3 (optional, default 1.225, sea-level air)\n"
        "              speed_of_sound   m/s    (optional, default 340, as the paper)\n"
        "  [model]     aero       compressible | incompressible | none\n"
        "                         (optional, default compressible: the paper's indicial functions)\n"
        "              lift_slope diederich | 2d (optional, default diederich, Eq. 15-16)\n"
        "              modes      Galerkin functions per field, 1..64 (optional, default 12)\n"
        "              normalisation  consistent | printed (optional, default consistent)\n"
        "              indicial_mach  normal | freestream (optional, default normal: M cos(sweep))\n"
        "A wing has exactly one of [beam] or [box] (+ [material]); [flow] and [model] are\n"
        "optional. The flight path is the Mach number at the [flow] density and speed of\n"
        "sound (speed = M a); with aero = incompressible M only scales the speed.\n",
        f);
}

static void help_main(FILE *f)
{
    fprintf(f,
            "usage: %s COMMAND FILE [options]\n"
            "       %s COMMAND --help\n"
            "Aeroelasticity of composite thin-walled wings (aeroel %d.%d.%d; Sina, Farsadi &\n"
            "Haddadpour, J. Vib. Acoust. 135 (2013)).\n\n"
            "commands:\n"
            "  modes FILE [--count K]            natural modes: mode,omega_rad_s,freq_hz,type\n"
            "  flutter FILE [--from M0] [--to M1] [--step DM] [--method state|pk]\n"
            "               [--shape CSV]        first instability: type, mach, speed, mode\n"
            "  divergence FILE                   static divergence: speed, mach\n"
            "  vg FILE [--from M0] [--to M1] [--steps N] [--modes K] [--svg PATH]\n"
            "                                    mach,speed,mode,sigma,omega_rad_s,zeta\n"
            "  response FILE --mach M --time T [--dt DT] [--init twist|bending|mode:K] [--svg PATH]\n"
            "                                    t,tip_bending,tip_twist (m, rad)\n\n"
            "options for every command:\n"
            "  --aero compressible|incompressible|none   override [model] aero\n"
            "  --help                                    this text\n\n"
            "exit status: 0 success, 1 error in the wing file or the analysis (one line\n"
            "on stderr: FILE:LINE: key 'NAME': message), 2 usage error.\n\n",
            prog, prog, AEROEL_VERSION_MAJOR, AEROEL_VERSION_MINOR, AEROEL_VERSION_PATCH);
    help_file(f);
}

static void help_command(const char *cmd)
{
    if (!strcmp(cmd, "modes"))
        printf("usage: %s modes FILE [--count K] [--aero MODEL]\n"
               "Natural modes of the cantilever (clamped root, free tip), lowest first, as CSV\n"
               "  mode,omega_rad_s,freq_hz,type\n"
               "type is the strain-energy share that dominates: bending, torsion or shear.\n"
               "--count K: number of modes (default 10, at most the degrees of freedom).\n"
               "Look for: the first bending and torsion frequencies; with a CAS box the\n"
               "bending-twist coupling a37 mixes them.\n", prog);
    else if (!strcmp(cmd, "flutter"))
        printf("usage: %s flutter FILE [--from M0] [--to M1] [--step DM] [--method state|pk]\n"
               "                [--shape CSV] [--aero MODEL]\n"
               "Raises the Mach number from M0 (default 0.05) to M1 (default 0.95; 0.9, the\n"
               "fit's limit, when compressible) in steps DM\n"
               "(default 0.05) at the [flow] density and speed of sound, and refines the first\n"
               "eigenvalue whose real part turns positive. Prints key = value lines:\n"
               "  type = flutter | divergence | none\n"
               "  mach, speed (m/s), frequency (rad/s), frequency_hz, mode\n"
               "  (mode: BD/TD bending/torsion dominant with frequency coalescence, PB/PT\n"
               "  without, DB/DT bending/torsion divergence, - none), then density,\n"
               "  speed_of_sound and aero. With no instability in range: type = none and\n"
               "  mach = speed = inf. With aero = none the structure alone cannot flutter:\n"
               "  type = none and a note line.\n"
               "  branch = K of N: the natural mode that dominates the unstable eigenvector;\n"
               "  resolved = no when K is in the upper half of the N discrete modes, which\n"
               "  the Galerkin basis does not converge: raise [model] modes.\n"
               "  An instability already present at M0 is reported with a note: it is not\n"
               "  a boundary (check the input, e.g. moduli in GPa instead of Pa).\n"
               "--shape CSV: the unstable mode along the span (state space), columns\n"
               "  z_m,v0_re,v0_im,phi_re,phi_im,thetax_re,thetax_im (m, rad) at 41\n"
               "  stations, scaled so that the larger of the tip deflection and the\n"
               "  semichord times the tip twist is 1 (real).\n"
               "--method pk: the p-k method with the exact strip loads (Possio's oscillating\n"
               "  airfoil) instead of the state space with the finite-state loads: flutter\n"
               "  only, an independent check of the boundary (mode PB/PT).\n", prog);
    else if (!strcmp(cmd, "divergence"))
        printf("usage: %s divergence FILE [--aero MODEL]\n"
               "Static divergence from (K_s - q_n K_a) x = 0 at the [flow] density and speed\n"
               "of sound. Prints speed = (m/s), mach =, dynamic_pressure = (Pa, normal to the\n"
               "reference axis); inf when the wing cannot diverge (e.g. wash-out).\n", prog);
    else if (!strcmp(cmd, "vg"))
        printf("usage: %s vg FILE [--from M0] [--to M1] [--steps N] [--modes K] [--svg PATH] [--aero MODEL]\n"
               "For N Mach numbers from M0 to M1 (defaults 0.05, 0.9, 18; --from = --to with\n"
               "--steps 1 gives one), the K lowest aeroelastic modes (default 6) tracked by\n"
               "eigenvector correlation, as CSV\n"
               "  mach,speed,mode,sigma,omega_rad_s,zeta\n"
               "sigma, omega: real (1/s) and imaginary (rad/s) parts of the eigenvalue;\n"
               "zeta = -sigma/|lambda|. --svg writes the V-g and V-omega diagrams.\n"
               "The branches are followed from near zero airspeed (M = 0.01), whatever M0.\n"
               "Mode 0 rows, when the wing diverges: the root that becomes divergence (real\n"
               "below it, often born as an aerodynamic lag root; sigma crosses zero at the\n"
               "divergence speed).\n"
               "Look for: the mode whose zeta crosses zero (flutter), and whether its\n"
               "frequency approaches another mode's (coalescence).\n", prog);
    else if (!strcmp(cmd, "response"))
        printf("usage: %s response FILE --mach M --time T [--dt DT] [--init twist|bending|mode:K]\n"
               "                [--svg PATH] [--aero MODEL]\n"
               "Integrates X_t = A X (the aeroelastic state space, lag states included) by\n"
               "classical RK4 from t = 0 to T at Mach M, and prints CSV t,tip_bending,tip_twist\n"
               "(m, rad). Start (released from rest, lag states zero):\n"
               "  twist   (default) static shape under a tip torque, tip twist 0.01 rad\n"
               "  bending static shape under a tip force, tip deflection 1 %% of the length\n"
               "  mode:K  natural mode K (1 = lowest), its dominant tip value 0.01 (rad, or\n"
               "          1 %% of the length)\n"
               "DT defaults to the smaller of T/2000 and 1/(2 |lambda|max) of A; at most\n"
               "5000 rows are printed (evenly decimated).\n"
               "Look for: decaying oscillation below the flutter Mach, growth above it.\n", prog);
    else {
        fprintf(stderr, "%s: unknown command '%s' (try %s --help)\n", prog, cli_show(cmd), prog);
        exit(2);
    }
}

static int usage(const char *fmt, const char *arg)
{
    fprintf(stderr, "%s: ", prog);
    fprintf(stderr, fmt, arg ? cli_show(arg) : "");
    fprintf(stderr, " (try %s --help)\n", prog);
    return 2;
}

/* ------------------------------------------------------------ options --- */
typedef struct opts {
    const char *cmd, *file, *svg, *init, *shape;
    int aero;                           /* -1 = the file's */
    int pk;                             /* flutter --method pk */
    double from, to, step, mach, time, dt;
    int has_from, has_to, has_step, has_mach, has_time, has_dt;
    int steps, has_steps, modes, has_modes, count, has_count;
} opts;

static int opt_num(const char *name, const char *v, double *out)
{
    if (!v) return usage("%s needs a value", name);
    if (cli_parse_number(v, out) || !(*out == *out) || fabs(*out) == INFINITY) {
        fprintf(stderr, "%s: %s: '%s' is not a finite number (try %s --help)\n", prog, name, cli_show(v), prog);
        return 2;
    }
    return 0;
}

static int opt_int(const char *name, const char *v, int lo, int hi, int *out)
{
    double d;
    if (!v) return usage("%s needs a value", name);
    if (cli_parse_number(v, &d) || d != floor(d) || d < lo || d > hi) {
        fprintf(stderr, "%s: %s: '%s' is not an integer in %d..%d (try %s --help)\n", prog, name, cli_show(v), lo,
                hi, prog);
        return 2;
    }
    *out = (int)d;
    return 0;
}

static int parse_opts(int argc, char **argv, opts *o)
{
    int i, r;
    memset(o, 0, sizeof *o);
    o->aero = -1;
    if (argc < 2) return usage("%smissing command", "");
    o->cmd = argv[1];
    if (!strcmp(o->cmd, "--help") || !strcmp(o->cmd, "-h") || !strcmp(o->cmd, "help")) {
        help_main(stdout);
        exit(0);
    }
    if (strcmp(o->cmd, "modes") != 0 && strcmp(o->cmd, "flutter") != 0 && strcmp(o->cmd, "divergence") != 0 &&
        strcmp(o->cmd, "vg") != 0 && strcmp(o->cmd, "response") != 0)
        return usage("unknown command '%s'", o->cmd);
    for (i = 2; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { help_command(o->cmd); exit(0); }
        if (a[0] == '-' && a[1] == '-') {
            r = 0;
            if (!strcmp(a, "--aero")) {
                if (!v) return usage("%s needs a value", a);
                if (cli_strieq(v, "compressible")) o->aero = AEROEL_AERO_COMPRESSIBLE;
                else if (cli_strieq(v, "incompressible")) o->aero = AEROEL_AERO_INCOMPRESSIBLE;
                else if (cli_strieq(v, "none")) o->aero = AEROEL_AERO_NONE;
                else return usage("--aero: '%s' is not compressible, incompressible or none", v);
            } else if (!strcmp(a, "--method")) {
                if (!v) return usage("%s needs a value", a);
                if (cli_strieq(v, "pk") || cli_strieq(v, "p-k")) o->pk = 1;
                else if (cli_strieq(v, "state") || cli_strieq(v, "state-space")) o->pk = 0;
                else return usage("--method: '%s' is not state or pk", v);
                if (strcmp(o->cmd, "flutter") != 0) return usage("--method applies to 'flutter' only%s", "");
            } else if (!strcmp(a, "--from")) { r = opt_num(a, v, &o->from); o->has_from = 1; }
            else if (!strcmp(a, "--to")) { r = opt_num(a, v, &o->to); o->has_to = 1; }
            else if (!strcmp(a, "--step")) { r = opt_num(a, v, &o->step); o->has_step = 1; }
            else if (!strcmp(a, "--mach")) { r = opt_num(a, v, &o->mach); o->has_mach = 1; }
            else if (!strcmp(a, "--time")) { r = opt_num(a, v, &o->time); o->has_time = 1; }
            else if (!strcmp(a, "--dt")) { r = opt_num(a, v, &o->dt); o->has_dt = 1; }
            else if (!strcmp(a, "--steps")) { r = opt_int(a, v, 1, 10000, &o->steps); o->has_steps = 1; }
            else if (!strcmp(a, "--modes")) { r = opt_int(a, v, 1, 3 * AEROEL_MAX_FUNCS, &o->modes); o->has_modes = 1; }
            else if (!strcmp(a, "--count")) { r = opt_int(a, v, 1, 3 * AEROEL_MAX_FUNCS, &o->count); o->has_count = 1; }
            else if (!strcmp(a, "--svg")) { if (!v || !*v) return usage("%s needs a path", a); o->svg = v; }
            else if (!strcmp(a, "--init")) { if (!v) return usage("%s needs a value", a); o->init = v; }
            else if (!strcmp(a, "--shape")) { if (!v || !*v) return usage("%s needs a path", a); o->shape = v; }
            else return usage("unknown option '%s'", a);
            if (r) return r;
            i++;
            continue;
        }
        if (o->file) return usage("unexpected argument '%s' (one FILE only)", a);
        o->file = a;
    }
    if (!o->file) return usage("%s: missing FILE", o->cmd);
    /* options that do not belong to the command */
    {
        int isvg = !strcmp(o->cmd, "vg"), isfl = !strcmp(o->cmd, "flutter"), isre = !strcmp(o->cmd, "response");
        if ((o->has_from || o->has_to) && !isvg && !isfl) return usage("--from/--to do not apply to '%s'", o->cmd);
        if (o->has_step && !isfl) return usage("--step does not apply to '%s' (vg takes --steps)", o->cmd);
        if ((o->has_steps || o->has_modes) && !isvg) return usage("--steps/--modes do not apply to '%s'", o->cmd);
        if (o->svg && !isvg && !isre) return usage("--svg does not apply to '%s'", o->cmd);
        if ((o->has_mach || o->has_time || o->has_dt || o->init) && !isre)
            return usage("--mach/--time/--dt/--init do not apply to '%s'", o->cmd);
        if (o->has_count && strcmp(o->cmd, "modes") != 0) return usage("--count does not apply to '%s'", o->cmd);
        if (o->shape && !isfl) return usage("--shape does not apply to '%s'", o->cmd);
    }
    return 0;
}

/* Mach range admissible for the model; returns 2 (usage) when not */
static int check_mach(const char *name, double m, int model)
{
    char b[32];
    snprintf(b, sizeof b, "%g", m);
    if (model == AEROEL_AERO_NONE ? m < 0.0 : m <= 0.0)
        { fprintf(stderr, "%s: %s: Mach number %s must be positive (try %s --help)\n", prog, name, b, prog); return 2; }
    if (model == AEROEL_AERO_COMPRESSIBLE && m > CLI_MACH_MAX)
        { fprintf(stderr, "%s: %s: Mach number %s: the compressible model holds for M <= %g\n", prog, name, b,
                  (double)CLI_MACH_MAX); return 2; }
    if (m > 20.0)
        { fprintf(stderr, "%s: %s: Mach number %s is absurd (at most 20)\n", prog, name, b); return 2; }
    return 0;
}

static const char *model_key_line(const cli_wing *w, char *buf, size_t n)
{
    snprintf(buf, n, "%d", w->line[K_AERO] ? w->line[K_AERO] : (w->sec_line[CLI_S_MODEL] ? w->sec_line[CLI_S_MODEL] : 1));
    return buf;
}

static int analysis_error(const cli_wing *w, const char *what, int s)
{
    char b[16];
    model_key_line(w, b, sizeof b);
    return cli_error(w->file, atoi(b), "aero", "%s failed: %s", what, aeroel_strerror(s));
}

/* ------------------------------------------------------------ modes --- */
static int cmd_modes(const opts *o, const cli_wing *w, cli_model *m)
{
    aeroel_modes md;
    int s = aeroel_modes_compute(&m->st, &md), k, n;
    (void)w;
    if (s != AEROEL_OK) return cli_error(w->file, w->line[K_LENGTH], "length", "modes failed: %s", aeroel_strerror(s));
    n = o->has_count ? o->count : 10;
    if (n > md.count) n = md.count;
    printf("mode,omega_rad_s,freq_hz,type\n");
    for (k = 0; k < n; k++)
        printf("%d,%.6g,%.6g,%s\n", k + 1, md.omega[k], md.omega[k] / (2.0 * CLI_PI),
               aeroel_mode_name(md.type[k]));
    aeroel_modes_free(&md);
    return 0;
}

/* ---------------------------------------------------------- flutter --- */
/* flutter --shape: the critical mode along the span; -1000 after a message */
static int write_shape(const char *path, aeroel_aeroelastic *ae, const cli_model *m, const aeroel_instability *r)
{
    double lam[2], *xr, *xi;
    FILE *f;
    int s, i;
    if (r->type == AEROEL_STABLE) {
        fprintf(stderr, "%s: --shape: no instability in range, no mode shape written\n", prog);
        return -1000;
    }
    xr = (double *)malloc(sizeof(double) * 2 * (size_t)ae->nstate);
    if (!xr) return AEROEL_ERR_NOMEM;
    xi = xr + ae->nstate;
    if ((s = aeroel_critical_mode(ae, m->density, m->speed_of_sound, r, lam, xr, xi)) != AEROEL_OK) {
        free(xr);
        return s;
    }
    if (!(f = fopen(path, "w"))) {
        fprintf(stderr, "%s: --shape: cannot write '%s'\n", prog, cli_show(path));
        free(xr);
        return -1000;
    }
    {   /* scale: the larger of the tip deflection and b times the tip twist = 1 */
        double a[7], b[7], cr, ci, c2, bs = m->wing.semichord;
        aeroel_structure_fields(&m->st, xr, m->length, a);
        aeroel_structure_fields(&m->st, xi, m->length, b);
        if (hypot(a[0], b[0]) >= bs * hypot(a[3], b[3])) { cr = a[0]; ci = b[0]; }
        else { cr = bs * a[3]; ci = bs * b[3]; }
        c2 = cr * cr + ci * ci;
        if (!(c2 > 0.0)) { cr = 1.0; ci = 0.0; c2 = 1.0; }
        fprintf(f, "z_m,v0_re,v0_im,phi_re,phi_im,thetax_re,thetax_im\n");
        for (i = 0; i <= 40; i++) {
            double z = m->length * i / 40.0, y[3][2];
            int j;
            const int fld[3] = {0, 3, 2};
            aeroel_structure_fields(&m->st, xr, z, a);
            aeroel_structure_fields(&m->st, xi, z, b);
            for (j = 0; j < 3; j++) {   /* (a + i b) / (cr + i ci) */
                y[j][0] = (a[fld[j]] * cr + b[fld[j]] * ci) / c2;
                y[j][1] = (b[fld[j]] * cr - a[fld[j]] * ci) / c2;
            }
            fprintf(f, "%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", z, y[0][0], y[0][1], y[1][0], y[1][1],
                    y[2][0], y[2][1]);
        }
    }
    free(xr);
    if (fclose(f) != 0) {
        fprintf(stderr, "%s: --shape: error writing '%s'\n", prog, cli_show(path));
        return -1000;
    }
    return AEROEL_OK;
}

static int cmd_flutter(const opts *o, const cli_wing *w, cli_model *m)
{
    aeroel_aeroelastic ae;
    aeroel_search sr;
    aeroel_instability r;
    int s;
    if (m->wing.model == AEROEL_AERO_NONE) {
        printf("type = none\nmach = inf\nspeed = inf\nfrequency = 0\nfrequency_hz = 0\nmode = -\n"
               "aero = none\nnote = structure only (aero = none): no aerodynamic forces, no flutter analysis\n");
        return 0;
    }
    memset(&sr, 0, sizeof sr);
    sr.mach_from = o->has_from ? o->from : 0.05;
    sr.mach_to = o->has_to ? o->to : m->wing.model == AEROEL_AERO_COMPRESSIBLE ? CLI_MACH_MAX : 0.95;
    sr.step = o->has_step ? o->step : 0.05;
    if ((s = check_mach("--from", sr.mach_from, m->wing.model)) || (s = check_mach("--to", sr.mach_to, m->wing.model)))
        return s;
    if (sr.mach_to < sr.mach_from) return usage("--to must not be below --from%s", "");
    if (!(sr.step > 0.0) || (sr.mach_to - sr.mach_from) / sr.step > 10000.0)
        return usage("--step must be positive and give at most 10000 points%s", "");
    if (cli_aero_init(w, m, &ae)) return 1;
    s = o->pk ? aeroel_flutter_pk(&ae, m->density, m->speed_of_sound, &sr, &r)
              : aeroel_stability(&ae, m->density, m->speed_of_sound, &sr, &r);
    if (s == AEROEL_OK && o->shape) s = write_shape(o->shape, &ae, m, &r);
    aeroel_aeroelastic_free(&ae);
    if (s == -1000) return 1;
    if (s != AEROEL_OK) return analysis_error(w, o->pk ? "the p-k flutter search" : "the stability search", s);
    if (r.type == AEROEL_STABLE)
        printf("type = none\nmach = inf\nspeed = inf\nfrequency = 0\nfrequency_hz = 0\nmode = -\n");
    else
        printf("type = %s\nmach = %.6g\nspeed = %.6g\nfrequency = %.6g\nfrequency_hz = %.6g\nmode = %s\n",
               r.type == AEROEL_FLUTTER ? "flutter" : "divergence", r.mach, r.speed, r.frequency,
               r.frequency / (2.0 * CLI_PI), r.code);
    printf("density = %.6g\nspeed_of_sound = %.6g\naero = %s\n", m->density, m->speed_of_sound,
           cli_aero_name(m->wing.model));
    printf("method = %s\n", o->pk ? "pk" : "state-space");
    if (r.type == AEROEL_STABLE) {
        printf("note = no instability for %g <= M <= %g\n", sr.mach_from, sr.mach_to);
        return 0;
    }
    printf("branch = %d of %d\nresolved = %s\n", r.branch, m->st.ndof, r.resolved ? "yes" : "no");
    if (r.at_start)
        printf("note = unstable at the first Mach number searched (%g): check the input\n", sr.mach_from);
    if (!r.resolved)
        printf("note = the unstable mode is natural mode %d of %d, beyond what %d functions per field "
               "resolve: not a converged result, raise [model] modes\n", r.branch, m->st.ndof, m->nfun);
    return 0;
}

/* ------------------------------------------------------- divergence --- */
static int cmd_divergence(const opts *o, const cli_wing *w, cli_model *m)
{
    aeroel_aeroelastic ae;
    double M = 0, U = 0, cl;
    int s;
    (void)o;
    if (m->wing.model == AEROEL_AERO_NONE) {
        printf("speed = inf\nmach = inf\ndynamic_pressure = inf\naero = none\n"
               "note = structure only (aero = none): no aerodynamic forces, no divergence\n");
        return 0;
    }
    if (cli_aero_init(w, m, &ae)) return 1;
    s = aeroel_divergence(&ae, m->density, m->speed_of_sound, &M, &U);
    aeroel_aeroelastic_free(&ae);
    if (s == AEROEL_ERR_RANGE && m->wing.model == AEROEL_AERO_COMPRESSIBLE) {
        /* library limitation: its fixed-point iteration in M can step past the
         * compressible fit's range (M <= CLI_MACH_MAX) before converging */
        printf("speed = nan\nmach = nan\ndynamic_pressure = nan\ndensity = %.6g\nspeed_of_sound = %.6g\n"
               "aero = compressible\nnote = undetermined: the divergence iteration left the compressible "
               "range M <= %g (try --aero incompressible for the static estimate)\n",
               m->density, m->speed_of_sound, (double)CLI_MACH_MAX);
        return 0;
    }
    if (s != AEROEL_OK) return analysis_error(w, "the divergence analysis", s);
    cl = cos(m->wing.sweep_deg * CLI_PI / 180.0);
    if (U == INFINITY || !(U == U))
        printf("speed = inf\nmach = inf\ndynamic_pressure = inf\n");
    else
        printf("speed = %.6g\nmach = %.6g\ndynamic_pressure = %.6g\n", U, M, 0.5 * m->density * U * U * cl * cl);
    printf("density = %.6g\nspeed_of_sound = %.6g\naero = %s\n", m->density, m->speed_of_sound,
           cli_aero_name(m->wing.model));
    return 0;
}

/* --------------------------------------------------------------- vg --- */
static int write_vg_svg(const char *path, const char *title, int nm, int nk, const double *speed,
                        const double *zeta, const double *freq)
{
    FILE *f = fopen(path, "w");
    cli_series *s;
    char (*names)[32];
    int k;
    if (!f) { fprintf(stderr, "%s: --svg: cannot write '%s'\n", prog, cli_show(path)); return 1; }
    s = (cli_series *)calloc((size_t)nk, sizeof *s);
    names = (char (*)[32])calloc((size_t)nk, sizeof *names);
    if (!s || !names) { fclose(f); free(s); free(names); return 1; }
    cli_svg_begin(f, 900, 460);
    for (k = 0; k < nk; k++) {
        snprintf(names[k], sizeof names[k], "mode %d", k + 1);
        s[k].name = names[k];
        s[k].n = nm;
        s[k].x = speed;
        s[k].y = zeta + k;
        s[k].stride = nk;
        s[k].dots = nm < 30 ? 2 : 0;
    }
    cli_svg_panel(f, 0, 0, 450, 460, title, "speed U (m/s)", "damping ratio zeta = -sigma/|lambda|", nk, s, NAN,
                  NAN, 0.0);
    for (k = 0; k < nk; k++) s[k].y = freq + k;
    cli_svg_panel(f, 450, 0, 450, 460, "V-omega", "speed U (m/s)", "frequency omega (rad/s)", nk, s, NAN, NAN, NAN);
    cli_svg_end(f);
    free(s);
    free(names);
    if (fclose(f) != 0) { fprintf(stderr, "%s: --svg: error writing '%s'\n", prog, cli_show(path)); return 1; }
    return 0;
}

static int cmd_vg(const opts *o, const cli_wing *w, cli_model *m)
{
    aeroel_aeroelastic ae;
    double m0 = o->has_from ? o->from : 0.05, m1 = o->has_to ? o->to : 0.9, *mach, *sig, *om, *zeta, *spd;
    double *ds, *dw;
    int n = o->has_steps ? o->steps : 18, nk = o->has_modes ? o->modes : 6, i, k, s;
    if ((s = check_mach("--from", m0, m->wing.model)) || (s = check_mach("--to", m1, m->wing.model))) return s;
    if (m1 < m0) return usage("--to must not be below --from%s", "");
    if (n == 1 && m1 != m0) return usage("--steps 1 needs --from equal to --to%s", "");
    if (n > 1 && m1 == m0) return usage("--from equal to --to needs --steps 1%s", "");
    if (nk > m->st.ndof) nk = m->st.ndof;
    if (cli_aero_init(w, m, &ae)) return 1;
    mach = (double *)malloc(sizeof(double) * ((size_t)n * (5 + 3 * (size_t)nk)));
    if (!mach) { aeroel_aeroelastic_free(&ae); return cli_error(w->file, 0, "-", "out of memory"); }
    spd = mach + n;
    sig = spd + n;
    om = sig + (size_t)n * nk;
    zeta = om + (size_t)n * nk;
    ds = zeta + (size_t)n * nk;
    dw = ds + n;
    for (i = 0; i < n; i++) {
        mach[i] = n == 1 ? m0 : m0 + (m1 - m0) * i / (n - 1);
        spd[i] = mach[i] * m->speed_of_sound;
    }
    s = aeroel_vg(&ae, m->density, m->speed_of_sound, n, mach, nk, sig, om);
    if (s == AEROEL_OK) s = aeroel_vg_static(&ae, m->density, m->speed_of_sound, n, mach, ds, dw, NULL);
    aeroel_aeroelastic_free(&ae);
    if (s != AEROEL_OK) { free(mach); return analysis_error(w, "the V-g analysis", s); }
    printf("mach,speed,mode,sigma,omega_rad_s,zeta\n");
    for (i = 0; i < n; i++) {
        if (ds[i] == ds[i]) {   /* mode 0: the root that becomes divergence */
            double mag = hypot(ds[i], dw[i]);
            printf("%.6g,%.6g,0,%.6g,%.6g,%.6g\n", mach[i], spd[i], ds[i], dw[i], mag > 0.0 ? -ds[i] / mag : 0.0);
        }
        for (k = 0; k < nk; k++) {
            double sg = sig[(size_t)i * nk + k], wv = om[(size_t)i * nk + k], mag = sqrt(sg * sg + wv * wv);
            double z = mag > 0.0 ? -sg / mag : 0.0;
            if (!(sg == sg)) z = NAN;
            zeta[(size_t)i * nk + k] = z;
            printf("%.6g,%.6g,%d,%.6g,%.6g,%.6g\n", mach[i], spd[i], k + 1, sg, wv, z);
        }
    }
    if (o->svg) {
        char title[160];
        snprintf(title, sizeof title, "V-g: %.100s (%s)", w->file, cli_aero_name(m->wing.model));
        s = write_vg_svg(o->svg, title, n, nk, spd, zeta, om);
    } else s = 0;
    free(mach);
    return s;
}

/* --------------------------------------------------------- response --- */
static int cmd_response(const opts *o, const cli_wing *w, cli_model *m);

int main(int argc, char **argv)
{
    opts o;
    cli_wing w;
    cli_model m;
    int r;
    if ((r = parse_opts(argc, argv, &o)) != 0) return r;
    if (cli_load(&w, o.file, o.aero)) return 1;
    if (cli_build(&w, o.aero, &m)) return 1;
    if (!strcmp(o.cmd, "modes")) r = cmd_modes(&o, &w, &m);
    else if (!strcmp(o.cmd, "flutter")) r = cmd_flutter(&o, &w, &m);
    else if (!strcmp(o.cmd, "divergence")) r = cmd_divergence(&o, &w, &m);
    else if (!strcmp(o.cmd, "vg")) r = cmd_vg(&o, &w, &m);
    else r = cmd_response(&o, &w, &m);
    cli_model_free(&m);
    if (r == 0 && (fflush(stdout) != 0 || ferror(stdout))) {
        fprintf(stderr, "%s: error writing the output\n", prog);
        r = 1;
    }
    return r;
}

static int cmd_response(const opts *o, const cli_wing *w, cli_model *m)
{
    aeroel_aeroelastic ae;
    aeroel_flow fl;
    aeroel_initial ic;
    aeroel_response_options ro;
    aeroel_response_output out;
    aeroel_response_result res;
    const aeroel_structure *st = &m->st;
    double *buf = NULL, zt;
    int nd = st->ndof, s, mode = 0, kind = 0, k;
    if (!o->has_mach) return usage("response needs --mach M%s", "");
    if (!o->has_time) return usage("response needs --time T (s)%s", "");
    if ((s = check_mach("--mach", o->mach, m->wing.model)) != 0) return s;
    if (!(o->time > 0.0) || o->time > 1e4) return usage("--time must be in (0, 1e4] s%s", "");
    if (o->has_dt && (!(o->dt > 0.0) || o->dt > o->time)) return usage("--dt must be in (0, T]%s", "");
    if (o->init) {
        if (!strcmp(o->init, "twist")) kind = 0;
        else if (!strcmp(o->init, "bending")) kind = 1;
        else if (!strncmp(o->init, "mode:", 5)) {
            double d;
            if (cli_parse_number(o->init + 5, &d) || d != floor(d) || d < 1 || d > nd) {
                fprintf(stderr, "%s: --init: '%s': K must be an integer in 1..%d (try %s --help)\n", prog,
                        cli_show(o->init), nd, prog);
                return 2;
            }
            kind = 2;
            mode = (int)d;
        } else return usage("--init: '%s' is not twist, bending or mode:K", o->init);
    }
    /* the start: a small static tip twist (0.01 rad) or tip deflection
     * (0.01 L), or natural mode K with that tip amplitude, released from rest */
    memset(&ic, 0, sizeof ic);
    if (kind == 2) {
        aeroel_modes md;
        if ((s = aeroel_modes_compute(st, &md)) != AEROEL_OK) return analysis_error(w, "the modes", s);
        ic.kind = AEROEL_IC_MODE;
        ic.mode = mode - 1;
        ic.amplitude = md.type[mode - 1] == AEROEL_MODE_TORSION ? 0.01 : 0.01 * st->length;
        aeroel_modes_free(&md);
    } else {
        ic.kind = AEROEL_IC_TIP;
        ic.tip = kind == 0 ? AEROEL_TIP_TWIST : AEROEL_TIP_DEFLECTION;
        ic.tip_twist = 0.01;
        ic.tip_deflection = 0.01 * st->length;
    }
    if (cli_aero_init(w, m, &ae)) return 1;
    fl.density = m->density; fl.speed_of_sound = m->speed_of_sound; fl.mach = o->mach;
    memset(&ro, 0, sizeof ro);
    ro.duration = o->time;
    ro.step = o->has_dt ? o->dt : 0.0;
    ro.sample_interval = o->time / 4000.0;     /* at most 4001 samples */
    if (ro.step > ro.sample_interval) ro.sample_interval = ro.step;
    s = aeroel_response_plan(&ae, &fl, &ro, &res);
    if (s == AEROEL_ERR_RANGE && o->has_dt) {
        aeroel_aeroelastic_free(&ae);
        fprintf(stderr, "%s: --dt: %g s is above the RK4 stability limit %.3g s of this model (|lambda|max = %.4g 1/s)\n",
                prog, o->dt, res.max_step, res.spectral_radius);
        return 2;
    }
    if (s == AEROEL_OK && res.nsteps > 20000000) {
        aeroel_aeroelastic_free(&ae);
        return cli_error(w->file, w->line[K_MODES] ? w->line[K_MODES] : 1, "modes",
                         "the response needs %d RK4 steps (stiff: |lambda|max = %.4g 1/s); shorten --time or "
                         "use fewer modes", res.nsteps, res.spectral_radius);
    }
    if (s == AEROEL_OK) {
        buf = (double *)malloc(sizeof(double) * (size_t)res.nsamples * (1 + AEROEL_RESPONSE_NVAL));
        if (!buf) { aeroel_aeroelastic_free(&ae); return cli_error(w->file, 0, "-", "out of memory"); }
        zt = st->length;
        memset(&out, 0, sizeof out);
        out.nstation = 1; out.z = &zt; out.capacity = res.nsamples;
        out.time = buf; out.values = buf + res.nsamples;
        s = aeroel_response(&ae, &fl, &ic, &ro, &out, &res);
        /* a state that overflows (far above the boundary) keeps its samples */
        if (s == AEROEL_ERR_NONFINITE && res.nsamples > 0) s = AEROEL_OK;
    }
    aeroel_aeroelastic_free(&ae);
    if (s != AEROEL_OK) { free(buf); return analysis_error(w, "the response", s); }
    printf("t,tip_bending,tip_twist\n");
    for (k = 0; k < res.nsamples; k++)
        printf("%.6g,%.6g,%.6g\n", out.time[k], out.values[(size_t)k * AEROEL_RESPONSE_NVAL + AEROEL_OUT_V0],
               out.values[(size_t)k * AEROEL_RESPONSE_NVAL + AEROEL_OUT_PHI]);
    if (o->svg) {
        FILE *f = fopen(o->svg, "w");
        cli_series sb, sw;
        char title[160];
        if (!f) { free(buf); fprintf(stderr, "%s: --svg: cannot write '%s'\n", prog, cli_show(o->svg)); return 1; }
        memset(&sb, 0, sizeof sb);
        sb.name = "tip bending v0(L)"; sb.n = res.nsamples; sb.x = out.time;
        sb.y = out.values + AEROEL_OUT_V0; sb.stride = AEROEL_RESPONSE_NVAL;
        sw = sb;
        sw.name = "tip twist phi(L)"; sw.y = out.values + AEROEL_OUT_PHI;
        snprintf(title, sizeof title, "Response at M = %g (%s)", o->mach, cli_aero_name(m->wing.model));
        cli_svg_begin(f, 900, 440);
        cli_svg_panel(f, 0, 0, 450, 440, title, "time t (s)", "tip bending (m)", 1, &sb, NAN, NAN, 0.0);
        cli_svg_panel(f, 450, 0, 450, 440, "tip twist", "time t (s)", "tip twist (rad)", 1, &sw, NAN, NAN, 0.0);
        cli_svg_end(f);
        if (fclose(f) != 0) { free(buf); fprintf(stderr, "%s: --svg: error writing '%s'\n", prog, cli_show(o->svg)); return 1; }
    }
    free(buf);
    return 0;
}
