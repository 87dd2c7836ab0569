/* A tiny FMI 2.0 co-simulation master for the closed loop of a plant and a controller library
 * on every platform (issue 24): loads both, instantiates them with their GUIDs, runs the paper
 * scenario (d steps from 1 to 5 m at t = 10 s; theta_c pulses to pi/2 over [1, 4) and [15, 18)
 * s; scenarios/paper.toml) with a fixed step of 1 ms and prints, at every point, the plant's and
 * the controller's Real outputs as hexadecimal floats ("%a": exact).
 *
 * usage: loop_master LOOP_VRS PLANT_LIB CONTROLLER_LIB STEPS [FLAGS [PLANT_RES CONTROLLER_RES]]
 * FLAGS (comma-separated, "-" for none): `limits` sets the rovers' limits on both (speed 0.8 m/s
 * and 1 rad/s, acceleration 2 m/s2 and 3 rad/s2: the controller's allocation, acceleration
 * limit and back-calculation act); `state` saves the controller's and the plant's FMU state
 * half-way, serialises, deserialises and restores it (the outputs must not change).
 * The resource URIs are for libraries that read resources (the Rust controller FMU).
 * With PLANT_LIB "-" no plant is loaded: the plant's outputs at each point are read from stdin,
 * a table this master printed (the controller alone is then driven with exactly those inputs).
 *
 * LOOP_VRS is the connection file the test writes from the two model descriptions (fmpy's
 * parser; python_harness/tests/c_controller.py write_loop_vrs): the GUIDs, the value references
 * and the connections by name (each controller input that is a plant output reads it, as the
 * PI's c.* and an any-heading LPV law's c.* and v.* do; the plant's v_cmd.* read the
 * controller's). The master knows nothing of the exporter's tables or of which controller it
 * drives. The communication order is the harness's: the controller reads the plant's outputs
 * and the reference at t, the plant reads the controller's command, then both step. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#ifdef _WIN32
#include <windows.h>
static void *open_library(const char *path) { return (void *)LoadLibraryA(path); }
static void *symbol(void *lib, const char *name) {
    FARPROC p = GetProcAddress((HMODULE)lib, name);
    void *q;
    memcpy(&q, &p, sizeof q);
    return q;
}
#else
#include <dlfcn.h>
static void *open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(void *lib, const char *name) { return dlsym(lib, name); }
#endif

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list ap;
    (void)env;
    fprintf(stderr, "[%s %d %s] ", name, (int)status, category);
    va_start(ap, message);
    vfprintf(stderr, message, ap);
    va_end(ap);
    fputc('\n', stderr);
}

typedef struct {
    fmi2InstantiateTYPE *instantiate;
    fmi2SetupExperimentTYPE *setup;
    fmi2EnterInitializationModeTYPE *enter;
    fmi2ExitInitializationModeTYPE *exit_init;
    fmi2SetRealTYPE *set_real;
    fmi2GetRealTYPE *get_real;
    fmi2DoStepTYPE *do_step;
    fmi2TerminateTYPE *terminate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2GetFMUstateTYPE *get_state;
    fmi2SetFMUstateTYPE *set_state;
    fmi2FreeFMUstateTYPE *free_state;
    fmi2SerializedFMUstateSizeTYPE *state_size;
    fmi2SerializeFMUstateTYPE *serialize;
    fmi2DeSerializeFMUstateTYPE *deserialize;
    fmi2Component c;
} fmu;

static int load_one(void *lib, const char *path, const char *name, void *dst) {
    void *p = symbol(lib, name);
    if (p == NULL) {
        fprintf(stderr, "%s: no symbol %s\n", path, name);
        return 0;
    }
    memcpy(dst, &p, sizeof p);
    return 1;
}

static int load(fmu *f, const char *path) {
    void *lib = open_library(path);
    int ok = 1;
    if (lib == NULL) {
        fprintf(stderr, "cannot load %s\n", path);
        return 0;
    }
    ok &= load_one(lib, path, "fmi2Instantiate", &f->instantiate);
    ok &= load_one(lib, path, "fmi2SetupExperiment", &f->setup);
    ok &= load_one(lib, path, "fmi2EnterInitializationMode", &f->enter);
    ok &= load_one(lib, path, "fmi2ExitInitializationMode", &f->exit_init);
    ok &= load_one(lib, path, "fmi2SetReal", &f->set_real);
    ok &= load_one(lib, path, "fmi2GetReal", &f->get_real);
    ok &= load_one(lib, path, "fmi2DoStep", &f->do_step);
    ok &= load_one(lib, path, "fmi2Terminate", &f->terminate);
    ok &= load_one(lib, path, "fmi2FreeInstance", &f->free_instance);
    ok &= load_one(lib, path, "fmi2GetFMUstate", &f->get_state);
    ok &= load_one(lib, path, "fmi2SetFMUstate", &f->set_state);
    ok &= load_one(lib, path, "fmi2FreeFMUstate", &f->free_state);
    ok &= load_one(lib, path, "fmi2SerializedFMUstateSize", &f->state_size);
    ok &= load_one(lib, path, "fmi2SerializeFMUstate", &f->serialize);
    ok &= load_one(lib, path, "fmi2DeSerializeFMUstate", &f->deserialize);
    return ok;
}

#define CHECK(call)                                                                            \
    do {                                                                                       \
        fmi2Status s_ = (call);                                                                \
        if (s_ > fmi2Warning) {                                                                \
            fprintf(stderr, "%s returned %d\n", #call, (int)s_);                               \
            return 3;                                                                          \
        }                                                                                      \
    } while (0)

/* save, serialise, deserialise and restore the FMU state of f */
static int round_trip_state(fmu *f) {
    fmi2FMUstate s = NULL, back = NULL;
    size_t size = 0;
    fmi2Byte *blob;
    CHECK(f->get_state(f->c, &s));
    CHECK(f->state_size(f->c, s, &size));
    blob = (fmi2Byte *)malloc(size);
    if (blob == NULL) return 4;
    CHECK(f->serialize(f->c, s, blob, size));
    CHECK(f->deserialize(f->c, blob, size, &back));
    CHECK(f->set_state(f->c, back));
    CHECK(f->free_state(f->c, &s));
    CHECK(f->free_state(f->c, &back));
    free(blob);
    return 0;
}

/* the paper scenario's reference at step k (t = k ms, in whole milliseconds: exact) */
static void reference(long k, double r[6]) {
    int pulse = (k >= 1000 && k < 4000) || (k >= 15000 && k < 18000);
    r[0] = 0.0;
    r[1] = 0.0;
    r[2] = pulse ? 1.5707963267948966 : 0.0;
    r[3] = k >= 10000 ? 5.0 : 1.0;
    r[4] = 0.0;
    r[5] = 0.0;
}

/* the connections of LOOP_VRS (see the usage above) */
#define MAX_VARS 64
typedef struct {
    unsigned n;
    fmi2ValueReference vr[MAX_VARS];
    unsigned from[MAX_VARS]; /* a connection's source: an index into the other side's outputs */
} vr_list;

typedef struct {
    char plant_guid[128], controller_guid[128];
    vr_list plant_outputs, controller_outputs, reference, measured, commands, plant_limits,
        controller_limits;
} connections;

/* one line "KEY N vr... " (or, with pairs, "KEY N vr from ...") of the connection file */
static int read_list(FILE *f, const char *key, int pairs, unsigned bound, vr_list *l) {
    char word[64];
    unsigned j;
    if (fscanf(f, "%63s %u", word, &l->n) != 2 || strcmp(word, key) != 0 || l->n > MAX_VARS) {
        fprintf(stderr, "loop vrs: expected \"%s\" and at most %d value references\n", key, MAX_VARS);
        return 1;
    }
    for (j = 0; j < l->n; j++) {
        if (fscanf(f, "%u", &l->vr[j]) != 1 || (pairs && fscanf(f, "%u", &l->from[j]) != 1)) {
            fprintf(stderr, "loop vrs: %s: entry %u is not a number\n", key, j);
            return 1;
        }
        if (pairs && l->from[j] >= bound) {
            fprintf(stderr, "loop vrs: %s: entry %u reads output %u of %u\n", key, j, l->from[j], bound);
            return 1;
        }
    }
    return 0;
}

static int read_connections(const char *path, connections *c) {
    FILE *f = fopen(path, "r");
    char word[64];
    int bad;
    if (f == NULL) {
        fprintf(stderr, "cannot open %s\n", path);
        return 1;
    }
    bad = fscanf(f, "%63s %127s", word, c->plant_guid) != 2 || strcmp(word, "plant_guid") != 0 ||
          fscanf(f, "%63s %127s", word, c->controller_guid) != 2 ||
          strcmp(word, "controller_guid") != 0;
    if (bad) fprintf(stderr, "loop vrs %s: expected plant_guid and controller_guid\n", path);
    bad = bad || read_list(f, "plant_outputs", 0, 0, &c->plant_outputs) ||
          read_list(f, "controller_outputs", 0, 0, &c->controller_outputs) ||
          read_list(f, "reference", 0, 0, &c->reference) ||
          read_list(f, "measured", 1, c->plant_outputs.n, &c->measured) ||
          read_list(f, "commands", 1, c->controller_outputs.n, &c->commands) ||
          read_list(f, "plant_limits", 0, 0, &c->plant_limits) ||
          read_list(f, "controller_limits", 0, 0, &c->controller_limits);
    fclose(f);
    if (!bad && (c->reference.n != 6 || c->plant_limits.n != 4 || c->controller_limits.n != 4)) {
        fprintf(stderr, "loop vrs %s: 6 references and 4 limits on each side expected\n", path);
        bad = 1;
    }
    return bad;
}

/* the values of the connections l, read from the outputs y of the other side */
static void gather(const vr_list *l, const double *y, double *out) {
    unsigned j;
    for (j = 0; j < l->n; j++) out[j] = y[l->from[j]];
}

/* replay: skips the header line of the table on stdin */
static int skip_line(void) {
    int ch;
    while ((ch = getchar()) != EOF && ch != '\n') {
    }
    return ch == EOF;
}

/* replay: the plant's outputs of the next row of the table on stdin (the time and the
 * controller's columns skipped) */
static int read_row(const connections *c, double *py) {
    double x;
    unsigned j;
    if (scanf("%la", &x) != 1) return 1;
    for (j = 0; j < c->plant_outputs.n; j++)
        if (scanf("%la", &py[j]) != 1) return 1;
    for (j = 0; j < c->controller_outputs.n; j++)
        if (scanf("%la", &x) != 1) return 1;
    return 0;
}

/* one row of the table: t, the plant's outputs, the controller's */
static void print_row(double t, const connections *c, const double *py, const double *ky) {
    unsigned j;
    printf("%a", t);
    for (j = 0; j < c->plant_outputs.n; j++) printf(" %a", py[j]);
    for (j = 0; j < c->controller_outputs.n; j++) printf(" %a", ky[j]);
    printf("\n");
}

static const double LIMITS[4] = {0.8, 1.0, 2.0, 3.0};

/* instantiates and initialises the controller up to its exit from initialisation mode
 * (its inputs at t = 0 set: the reference and what it measures) and the plant (unless
 * replaying), the plant's outputs at t = 0 into py */
static int start(fmu *p, fmu *k, const connections *c, int limits, int replay, const char *pres,
                 const char *kres, const fmi2CallbackFunctions *cb, double *py) {
    double r[6], m[MAX_VARS];
    k->c = k->instantiate("controller", fmi2CoSimulation, c->controller_guid, kres, cb, fmi2False,
                          fmi2False);
    if (k->c == NULL) {
        fprintf(stderr, "instantiation failed\n");
        return 3;
    }
    CHECK(k->setup(k->c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
    CHECK(k->enter(k->c));
    if (limits) CHECK(k->set_real(k->c, c->controller_limits.vr, 4, LIMITS));
    if (replay) {
        if (skip_line() != 0 || read_row(c, py) != 0) return 5;
    } else {
        p->c = p->instantiate("plant", fmi2CoSimulation, c->plant_guid, pres, cb, fmi2False,
                              fmi2False);
        if (p->c == NULL) {
            fprintf(stderr, "instantiation failed\n");
            return 3;
        }
        CHECK(p->setup(p->c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
        CHECK(p->enter(p->c));
        if (limits) CHECK(p->set_real(p->c, c->plant_limits.vr, 4, LIMITS));
        CHECK(p->exit_init(p->c));
        CHECK(p->get_real(p->c, c->plant_outputs.vr, c->plant_outputs.n, py));
    }
    reference(0, r);
    CHECK(k->set_real(k->c, c->reference.vr, 6, r));
    gather(&c->measured, py, m);
    CHECK(k->set_real(k->c, c->measured.vr, c->measured.n, m));
    CHECK(k->exit_init(k->c));
    return 0;
}

int main(int argc, char **argv) {
    const fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    static connections c;
    fmu p, k;
    double h = 1e-3, py[MAX_VARS], ky[MAX_VARS], r[6], m[MAX_VARS], u[MAX_VARS];
    long steps, n;
    unsigned j;
    int e, limits = 0, state = 0, replay;
    const char *pres = NULL, *kres = NULL;
    if (argc < 5) {
        fprintf(stderr,
                "usage: %s LOOP_VRS PLANT_LIB CONTROLLER_LIB STEPS [FLAGS [PLANT_RES CONTROLLER_RES]]\n",
                argv[0]);
        return 1;
    }
    if (read_connections(argv[1], &c) != 0) return 1;
    steps = strtol(argv[4], NULL, 10);
    if (argc > 5) {
        limits = strstr(argv[5], "limits") != NULL;
        state = strstr(argv[5], "state") != NULL;
    }
    if (argc > 7) {
        pres = argv[6];
        kres = argv[7];
    }
    replay = strcmp(argv[2], "-") == 0;
    if ((!replay && !load(&p, argv[2])) || !load(&k, argv[3])) return 2;
    e = start(&p, &k, &c, limits, replay, pres, kres, &cb, py);
    if (e != 0) return e;
    printf("t");
    for (j = 0; j < c.plant_outputs.n + c.controller_outputs.n; j++) printf(" y%u", j);
    printf("\n");
    for (n = 0; n <= steps; n++) {
        double t = (double)n * h;
        if (replay) {
            if (n > 0 && read_row(&c, py) != 0) return 5;
        } else {
            CHECK(p.get_real(p.c, c.plant_outputs.vr, c.plant_outputs.n, py));
        }
        reference(n, r);
        CHECK(k.set_real(k.c, c.reference.vr, 6, r));
        gather(&c.measured, py, m);
        CHECK(k.set_real(k.c, c.measured.vr, c.measured.n, m));
        CHECK(k.get_real(k.c, c.controller_outputs.vr, c.controller_outputs.n, ky));
        print_row(t, &c, py, ky);
        if (n == steps) break;
        gather(&c.commands, ky, u);
        if (!replay) CHECK(p.set_real(p.c, c.commands.vr, c.commands.n, u));
        if (state && n == steps / 2) {
            e = round_trip_state(&k);
            if (e == 0 && !replay) e = round_trip_state(&p);
            if (e != 0) return e;
        }
        CHECK(k.do_step(k.c, t, h, fmi2True));
        if (!replay) CHECK(p.do_step(p.c, t, h, fmi2True));
    }
    CHECK(k.terminate(k.c));
    k.free_instance(k.c);
    if (!replay) {
        CHECK(p.terminate(p.c));
        p.free_instance(p.c);
    }
    return 0;
}
