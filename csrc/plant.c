/* TwoRoverPlant in C99: the numerics of src/plant/mod.rs and src/models/plant.rs, the same
 * algorithms in the same order of operations (compile with -ffp-contract=off, no fused
 * multiply-add), so that a step agrees with the Rust FMU's to rounding: the exact step of each
 * channel v' = -a v + k u (phi functions by series near 0), the speed limit, the acceleration
 * limit with its closed-form switching time, measurement noise from counter-based SplitMix64
 * with Box-Muller, the delay of whole steps, and the cluster kinematics (eqs. 3-7).
 * Value references, start values, ranges and the reasons of the range errors are generated
 * (clpv_model.h, clpv_model.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "clpv.h"

#define PI 3.14159265358979323846
#define SAMPLE 18 /* one measured sample: r (6), v (6), c (6) */
#define INTERNAL_FIXED 15

typedef struct {
    double m[2], inertia[2], b, b_theta, k;
    int friction_compensation, nominal_tuning;
    double m_nom[2], inertia_nom[2], b_nom, b_theta_nom, v_max[2], a_max[2];
} params;

typedef struct {
    int valid;
    double h;
    double a[6], k[6], e[6], g1[6], g2[6];
    int unlimited;
} coefficients;

struct clpv_model {
    params p;
    double r[6], v[6];
    coefficients c;
    double last_theta_c;
    double sigma[2];
    uint64_t seed;
    size_t delay;
    uint64_t samples;
    /* the last delay + 1 samples, oldest first, as a ring of `cap` samples from `head` */
    double *hist;
    size_t cap, len, head;
    int initialized;
};

const size_t clpv_model_size = sizeof(struct clpv_model);

static const unsigned VR_C0[6] = {CLPV_VR_c0_xc, CLPV_VR_c0_yc, CLPV_VR_c0_theta_c,
                                  CLPV_VR_c0_d, CLPV_VR_c0_phi1, CLPV_VR_c0_phi2};
static const char *const C0_NAMES[6] = {"xc", "yc", "theta_c", "d", "phi1", "phi2"};
static const double C0_MIN[6] = {CLPV_MIN_c0_xc, CLPV_MIN_c0_yc, CLPV_MIN_c0_theta_c,
                                 CLPV_MIN_c0_d, CLPV_MIN_c0_phi1, CLPV_MIN_c0_phi2};
static const double C0_MAX[6] = {CLPV_MAX_c0_xc, CLPV_MAX_c0_yc, CLPV_MAX_c0_theta_c,
                                 CLPV_MAX_c0_d, CLPV_MAX_c0_phi1, CLPV_MAX_c0_phi2};
static const unsigned VR_R[6] = {CLPV_VR_r_x1, CLPV_VR_r_y1, CLPV_VR_r_theta1,
                                 CLPV_VR_r_x2, CLPV_VR_r_y2, CLPV_VR_r_theta2};
static const unsigned VR_V[6] = {CLPV_VR_v_x1, CLPV_VR_v_y1, CLPV_VR_v_theta1,
                                 CLPV_VR_v_x2, CLPV_VR_v_y2, CLPV_VR_v_theta2};
static const unsigned VR_C[6] = {CLPV_VR_c_xc, CLPV_VR_c_yc, CLPV_VR_c_theta_c,
                                 CLPV_VR_c_d, CLPV_VR_c_phi1, CLPV_VR_c_phi2};
static const unsigned VR_U[6] = {CLPV_VR_v_cmd_x1, CLPV_VR_v_cmd_y1, CLPV_VR_v_cmd_theta1,
                                 CLPV_VR_v_cmd_x2, CLPV_VR_v_cmd_y2, CLPV_VR_v_cmd_theta2};
static const char *const CHANNELS[6] = {"x1", "y1", "theta1", "x2", "y2", "theta2"};

/* ------------------------------------------------------------------------------------------
 * parameters (src/plant/mod.rs PlantParams) */

static params read_params(const clpv_values *v) {
    params p;
    const double *x = v->real;
    p.m[0] = x[CLPV_VR_m1];
    p.m[1] = x[CLPV_VR_m2];
    p.inertia[0] = x[CLPV_VR_I1];
    p.inertia[1] = x[CLPV_VR_I2];
    p.b = x[CLPV_VR_b];
    p.b_theta = x[CLPV_VR_b_theta];
    p.k = x[CLPV_VR_K];
    p.friction_compensation = v->boolean[CLPV_VR_friction_compensation] != 0;
    p.nominal_tuning = v->boolean[CLPV_VR_inner_loop_nominal] != 0;
    p.m_nom[0] = x[CLPV_VR_m1_nom];
    p.m_nom[1] = x[CLPV_VR_m2_nom];
    p.inertia_nom[0] = x[CLPV_VR_I1_nom];
    p.inertia_nom[1] = x[CLPV_VR_I2_nom];
    p.b_nom = x[CLPV_VR_b_nom];
    p.b_theta_nom = x[CLPV_VR_b_theta_nom];
    p.v_max[0] = x[CLPV_VR_v_max_translation];
    p.v_max[1] = x[CLPV_VR_v_max_rotation];
    p.a_max[0] = x[CLPV_VR_a_max_translation];
    p.a_max[1] = x[CLPV_VR_a_max_rotation];
    return p;
}

/* each channel's (a, k) in v' = -a v + k u */
static void channel_dynamics(const params *p, double a[6], double k[6]) {
    int i, j;
    for (i = 0; i < 2; i++) {
        double m = p->m[i], mn = p->nominal_tuning ? p->m_nom[i] : p->m[i];
        double in = p->inertia[i], inn = p->nominal_tuning ? p->inertia_nom[i] : p->inertia[i];
        double bn = p->nominal_tuning ? p->b_nom : p->b;
        double btn = p->nominal_tuning ? p->b_theta_nom : p->b_theta;
        double ms[3], mns[3], bs[3], bns[3];
        ms[0] = ms[1] = m;
        ms[2] = in;
        mns[0] = mns[1] = mn;
        mns[2] = inn;
        bs[0] = bs[1] = p->b;
        bs[2] = p->b_theta;
        bns[0] = bns[1] = bn;
        bns[2] = btn;
        for (j = 0; j < 3; j++) {
            double bc = p->friction_compensation ? bns[j] : 0.0;
            double ratio = mns[j] == ms[j] ? 1.0 : mns[j] / ms[j];
            double gain = p->k * ratio;
            k[3 * i + j] = gain;
            a[3 * i + j] = bs[j] == bc ? gain : gain + (bs[j] - bc) / ms[j];
        }
    }
}

static int validate(const params *p, char *err, size_t n) {
    const char *pos_names[9] = {"m1", "m2", "I1", "I2", "K", "m1_nom", "m2_nom", "I1_nom", "I2_nom"};
    double pos[9];
    const char *nn_names[8] = {"b", "b_theta", "b_nom", "b_theta_nom", "v_max_translation",
                               "v_max_rotation", "a_max_translation", "a_max_rotation"};
    double nn[8], a[6], k[6];
    char buf[CLPV_NUM];
    int i;
    pos[0] = p->m[0]; pos[1] = p->m[1]; pos[2] = p->inertia[0]; pos[3] = p->inertia[1];
    pos[4] = p->k; pos[5] = p->m_nom[0]; pos[6] = p->m_nom[1]; pos[7] = p->inertia_nom[0];
    pos[8] = p->inertia_nom[1];
    for (i = 0; i < 9; i++) {
        if (!(isfinite(pos[i]) && pos[i] > 0.0)) {
            snprintf(err, n, "parameter %s = %s must be finite and > 0", pos_names[i], clpv_fmt(buf, pos[i]));
            return CLPV_ERROR;
        }
    }
    nn[0] = p->b; nn[1] = p->b_theta; nn[2] = p->b_nom; nn[3] = p->b_theta_nom;
    nn[4] = p->v_max[0]; nn[5] = p->v_max[1]; nn[6] = p->a_max[0]; nn[7] = p->a_max[1];
    for (i = 0; i < 8; i++) {
        if (!(isfinite(nn[i]) && nn[i] >= 0.0)) {
            snprintf(err, n, "parameter %s = %s must be finite and >= 0 (0: none)", nn_names[i],
                     clpv_fmt(buf, nn[i]));
            return CLPV_ERROR;
        }
    }
    channel_dynamics(p, a, k);
    for (i = 0; i < 6; i++) {
        if (!(a[i] > 0.0)) {
            snprintf(err, n,
                     "the inner loop of channel %s is not stable (pole %s): the nominal friction "
                     "b_nom / b_theta_nom over-compensates the true one by more than K M_nom",
                     CHANNELS[i], clpv_fmt(buf, -a[i]));
            return CLPV_ERROR;
        }
    }
    return CLPV_OK;
}

/* ------------------------------------------------------------------------------------------
 * the exact step (src/plant/mod.rs) */

/* phi1(x) = (e^x - 1)/x and phi2(x) = (e^x - 1 - x)/x^2, accurate near 0 */
static void phi12(double x, double *p1, double *p2) {
    if (fabs(x) < 1e-3) {
        *p1 = 1.0 + x / 2.0 + x * x / 6.0 + x * x * x / 24.0 + x * x * x * x / 120.0;
        *p2 = 0.5 + x / 6.0 + x * x / 24.0 + x * x * x / 120.0 + x * x * x * x / 720.0;
    } else {
        double em1 = expm1(x);
        *p1 = em1 / x;
        *p2 = (em1 - x) / (x * x);
    }
}

static void coefficients_new(const params *p, double h, coefficients *s) {
    int k;
    channel_dynamics(p, s->a, s->k);
    s->h = h;
    s->unlimited = !(p->v_max[0] > 0.0 || p->v_max[1] > 0.0 || p->a_max[0] > 0.0 || p->a_max[1] > 0.0);
    for (k = 0; k < 6; k++) {
        double x = -s->a[k] * h, p1, p2;
        phi12(x, &p1, &p2);
        s->e[k] = exp(x);
        s->g1[k] = h * p1;
        s->g2[k] = h * h * p2;
    }
    s->valid = 1;
}

/* v' = clamp(c - a v, -amax, amax), r' = v over h, exactly */
static void limited_channel(double a, double c, double amax, double r0, double v0, double h,
                            double *r, double *v) {
    double f0 = c - a * v0, s, t1, v1, r1, tau, x, p1, p2, g1, g2;
    if (fabs(f0) <= amax) {
        tau = h;
        r1 = r0;
        v1 = v0;
    } else {
        s = f0 > 0.0 ? 1.0 : -1.0;
        t1 = ((c - s * amax) / a - v0) / (s * amax);
        if (t1 >= h) {
            *r = r0 + v0 * h + 0.5 * s * amax * h * h;
            *v = v0 + s * amax * h;
            return;
        }
        v1 = v0 + s * amax * t1;
        r1 = r0 + v0 * t1 + 0.5 * s * amax * t1 * t1;
        tau = h - t1;
    }
    x = -a * tau;
    phi12(x, &p1, &p2);
    g1 = tau * p1;
    g2 = tau * tau * p2;
    *r = r1 + g1 * v1 + g2 * c;
    *v = exp(x) * v1 + g1 * c;
}

static double clamp(double x, double lo, double hi) {
    if (x < lo) return lo;
    if (x > hi) return hi;
    return x;
}

static void step_with(const params *p, const coefficients *c, const double r0[6],
                      const double v0[6], const double *u, double r[6], double v[6]) {
    int k;
    if (c->unlimited) {
        for (k = 0; k < 6; k++) {
            double ku = c->k[k] * u[k];
            v[k] = c->e[k] * v0[k] + c->g1[k] * ku;
            r[k] = r0[k] + c->g1[k] * v0[k] + c->g2[k] * ku;
        }
        return;
    }
    for (k = 0; k < 6; k++) {
        int rot = k % 3 == 2;
        double vmax = p->v_max[rot] > 0.0 ? p->v_max[rot] : HUGE_VAL;
        double amax = p->a_max[rot] > 0.0 ? p->a_max[rot] : HUGE_VAL;
        double ku = c->k[k] * clamp(u[k], -vmax, vmax);
        if (isfinite(amax)) {
            limited_channel(c->a[k], ku, amax, r0[k], v0[k], c->h, &r[k], &v[k]);
        } else {
            v[k] = c->e[k] * v0[k] + c->g1[k] * ku;
            r[k] = r0[k] + c->g1[k] * v0[k] + c->g2[k] * ku;
        }
    }
}

/* ------------------------------------------------------------------------------------------
 * kinematics (src/cluster/mod.rs) */

static double wrap_angle(double a) {
    double w;
    if (!isfinite(a)) return a;
    if (fabs(a) < 2.0 * PI) {
        w = a < 0.0 ? a + 2.0 * PI : a;
    } else {
        w = fmod(a, 2.0 * PI);
        if (w < 0.0) w += 2.0 * PI;
    }
    if (w > PI) w -= 2.0 * PI;
    return w;
}

/* 0: c = f(r); 1: singular (d below the limit, *d set); 2: a coordinate not finite */
static int forward(const double r[6], double c[6], double *dout) {
    double dx, dy, d, thc;
    int i;
    for (i = 0; i < 6; i++)
        if (!isfinite(r[i])) return 2;
    dx = r[0] - r[3];
    dy = r[1] - r[4];
    d = 0.5 * hypot(dx, dy);
    *dout = d;
    if (d < CLPV_PLANT_D_MIN) return 1;
    thc = atan2(dy, dx);
    c[0] = 0.5 * (r[0] + r[3]);
    c[1] = 0.5 * (r[1] + r[4]);
    c[2] = thc;
    c[3] = d;
    c[4] = wrap_angle(r[2] - thc);
    c[5] = wrap_angle(r[5] - thc);
    return 0;
}

/* ------------------------------------------------------------------------------------------
 * the measurement (src/models/plant.rs) */

static uint64_t splitmix64(uint64_t z) {
    z += 0x9e3779b97f4a7c15u;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* a standard normal variate for (seed, n, j): Box-Muller on two counter-based uniforms */
static double gaussian(uint64_t seed, uint64_t n, uint64_t j) {
    uint64_t z1 = splitmix64(seed ^ splitmix64(n * 8u + j));
    uint64_t z2 = splitmix64(z1);
    double two53 = 9007199254740992.0;
    double u1 = ((double)(z1 >> 11) + 1.0) / two53;
    double u2 = (double)(z2 >> 11) / two53;
    return sqrt(-2.0 * log(u1)) * cos(2.0 * PI * u2);
}

typedef struct {
    double sigma[2];
    uint64_t seed;
    size_t delay;
} sensor;

static int read_sensor(const clpv_values *v, sensor *s, char *err, size_t n) {
    const char *names[2] = {"noise_position", "noise_heading"};
    char buf[CLPV_NUM];
    int32_t delay;
    int i;
    s->sigma[0] = v->real[CLPV_VR_noise_position];
    s->sigma[1] = v->real[CLPV_VR_noise_heading];
    for (i = 0; i < 2; i++) {
        if (!(isfinite(s->sigma[i]) && s->sigma[i] >= 0.0)) {
            snprintf(err, n, "parameter %s = %s must be finite and >= 0 (0: none)", names[i],
                     clpv_fmt(buf, s->sigma[i]));
            return CLPV_ERROR;
        }
    }
    delay = v->integer[CLPV_VR_delay_steps];
    if (!(delay >= 0 && delay <= CLPV_PLANT_MAX_DELAY_STEPS)) {
        snprintf(err, n, "parameter delay_steps = %ld must be in 0..=%ld communication steps",
                 (long)delay, (long)CLPV_PLANT_MAX_DELAY_STEPS);
        return CLPV_ERROR;
    }
    s->seed = (uint64_t)(uint32_t)v->integer[CLPV_VR_noise_seed];
    s->delay = (size_t)delay;
    return CLPV_OK;
}

static double *hist_at(const clpv_model *m, size_t i) {
    return m->hist + SAMPLE * ((m->head + i) % m->cap);
}

/* measures, records the sample and writes the outputs; logs a warning and returns
 * CLPV_WARNING when the measured formation is singular */
static int write_outputs(clpv_ctx *ctx, clpv_model *m, clpv_values *vals) {
    double r[6], c[6], d = 0.0;
    const double *shown;
    char msg[256], b1[CLPV_NUM], b2[CLPV_NUM];
    int j, warn = 0, kind;
    memcpy(r, m->r, sizeof r);
    if (m->sigma[0] > 0.0 || m->sigma[1] > 0.0) {
        for (j = 0; j < 6; j++) {
            double sigma = m->sigma[j % 3 == 2];
            if (sigma > 0.0) r[j] += sigma * gaussian(m->seed, m->samples, (uint64_t)j);
        }
    }
    m->samples += 1;
    kind = forward(r, c, &d);
    if (kind == 0) {
        m->last_theta_c = c[2];
    } else if (kind == 1) {
        double thc = m->last_theta_c;
        c[0] = 0.5 * (r[0] + r[3]);
        c[1] = 0.5 * (r[1] + r[4]);
        c[2] = thc;
        c[3] = d;
        c[4] = wrap_angle(r[2] - thc);
        c[5] = wrap_angle(r[5] - thc);
        snprintf(msg, sizeof msg,
                 "singular formation: the rovers coincide (d = %s m); theta_c held at %s rad",
                 clpv_fmt(b1, d), clpv_fmt(b2, thc));
        warn = 1;
    } else {
        for (j = 0; j < 6; j++) c[j] = vals->real[VR_C[j]];
        snprintf(msg, sizeof msg, "cluster variables not updated: a coordinate is NaN or infinite");
        warn = 1;
    }
    if (m->delay == 0) {
        m->len = 0;
        m->head = 0;
        for (j = 0; j < 6; j++) {
            vals->real[VR_R[j]] = r[j];
            vals->real[VR_V[j]] = m->v[j];
            vals->real[VR_C[j]] = c[j];
        }
    } else {
        double *slot;
        if (m->len == m->cap) { /* full: the oldest goes */
            m->head = (m->head + 1) % m->cap;
            m->len -= 1;
        }
        slot = hist_at(m, m->len);
        memcpy(slot, r, 6 * sizeof(double));
        memcpy(slot + 6, m->v, 6 * sizeof(double));
        memcpy(slot + 12, c, 6 * sizeof(double));
        m->len += 1;
        shown = hist_at(m, 0);
        for (j = 0; j < 6; j++) {
            vals->real[VR_R[j]] = shown[j];
            vals->real[VR_V[j]] = shown[6 + j];
            vals->real[VR_C[j]] = shown[12 + j];
        }
    }
    if (warn) {
        clpv_warn(ctx, msg);
        return CLPV_WARNING;
    }
    return CLPV_OK;
}

/* ------------------------------------------------------------------------------------------
 * the model interface (clpv.h) */

void clpv_model_fresh(clpv_model *m) {
    clpv_values start;
    memset(m, 0, sizeof *m);
    memcpy(start.real, clpv_real_start, sizeof start.real);
    memcpy(start.integer, clpv_integer_start, sizeof start.integer);
    memcpy(start.boolean, clpv_boolean_start, sizeof start.boolean);
    m->p = read_params(&start);
    m->seed = 1;
}

void clpv_model_release(clpv_ctx *ctx, clpv_model *m) {
    clpv_release(ctx, m->hist);
    m->hist = NULL;
    m->cap = m->len = m->head = 0;
}

int clpv_model_copy(clpv_ctx *ctx, clpv_model *dst, const clpv_model *src) {
    size_t i;
    *dst = *src;
    dst->hist = NULL;
    if (src->cap > 0) {
        dst->hist = (double *)clpv_alloc(ctx, src->cap * SAMPLE, sizeof(double));
        if (dst->hist == NULL) {
            dst->cap = dst->len = dst->head = 0;
            return CLPV_ERROR;
        }
        dst->head = 0;
        for (i = 0; i < src->len; i++)
            memcpy(dst->hist + SAMPLE * i, hist_at(src, i), SAMPLE * sizeof(double));
    }
    return CLPV_OK;
}

int clpv_model_initialize(clpv_ctx *ctx, clpv_model *m, clpv_values *v, char *err, size_t n) {
    params p = read_params(v);
    double c0[6], s, co;
    char b1[CLPV_NUM], b2[CLPV_NUM], b3[CLPV_NUM];
    sensor sn;
    double *hist = NULL;
    int k;
    if (validate(&p, err, n) != CLPV_OK) return CLPV_ERROR;
    for (k = 0; k < 6; k++) c0[k] = v->real[VR_C0[k]];
    for (k = 0; k < 6; k++) {
        if (!(c0[k] >= C0_MIN[k] && c0[k] <= C0_MAX[k])) {
            snprintf(err, n, "parameter c0.%s = %s %s is outside the plant's range [%s, %s] %s: %s",
                     C0_NAMES[k], clpv_fmt(b1, c0[k]), clpv_plant_cluster_unit[k],
                     clpv_fmt(b2, C0_MIN[k]), clpv_fmt(b3, C0_MAX[k]), clpv_plant_cluster_unit[k],
                     clpv_plant_pose_reason[k]);
            return CLPV_ERROR;
        }
    }
    if (read_sensor(v, &sn, err, n) != CLPV_OK) return CLPV_ERROR;
    if (sn.delay > 0 && m->cap != sn.delay + 1) {
        hist = (double *)clpv_alloc(ctx, (sn.delay + 1) * SAMPLE, sizeof(double));
        if (hist == NULL) {
            snprintf(err, n, "out of memory for the delay line of delay_steps = %lu",
                     (unsigned long)sn.delay);
            return CLPV_ERROR;
        }
    }
    /* everything checked: commit */
    if (hist != NULL) {
        clpv_release(ctx, m->hist);
        m->hist = hist;
        m->cap = sn.delay + 1;
    }
    m->len = m->head = 0;
    m->sigma[0] = sn.sigma[0];
    m->sigma[1] = sn.sigma[1];
    m->seed = sn.seed;
    m->delay = sn.delay;
    m->samples = 0;
    m->p = p;
    /* inverse kinematics (src/cluster/mod.rs inverse) */
    s = sin(c0[2]);
    co = cos(c0[2]);
    m->r[0] = c0[0] + c0[3] * co;
    m->r[1] = c0[1] + c0[3] * s;
    m->r[2] = c0[4] + c0[2];
    m->r[3] = c0[0] - c0[3] * co;
    m->r[4] = c0[1] - c0[3] * s;
    m->r[5] = c0[5] + c0[2];
    for (k = 0; k < 6; k++) m->v[k] = 0.0;
    m->c.valid = 0;
    m->last_theta_c = c0[2];
    m->initialized = 1;
    write_outputs(ctx, m, v);
    return CLPV_OK;
}

int clpv_model_do_step(clpv_ctx *ctx, clpv_model *m, clpv_values *v, double t, double h,
                       char *err, size_t n) {
    double r[6], vel[6], u[6];
    char buf[CLPV_NUM];
    int k;
    (void)t;
    if (!(m->c.valid && m->c.h == h)) coefficients_new(&m->p, h, &m->c);
    for (k = 0; k < 6; k++) u[k] = v->real[VR_U[k]];
    step_with(&m->p, &m->c, m->r, m->v, u, r, vel);
    for (k = 0; k < 6; k++) {
        if (!(isfinite(r[k]) && isfinite(vel[k]))) {
            snprintf(err, n, "the state left the finite range over a step of %s s (inputs too large?)",
                     clpv_fmt(buf, h));
            return CLPV_ERROR;
        }
    }
    memcpy(m->r, r, sizeof r);
    memcpy(m->v, vel, sizeof vel);
    return write_outputs(ctx, m, v);
}

/* no direct feedthrough: the outputs depend on the state alone */
int clpv_model_update_outputs(clpv_ctx *ctx, clpv_model *m, clpv_values *v, char *err, size_t n) {
    (void)ctx;
    (void)m;
    (void)v;
    (void)err;
    (void)n;
    return CLPV_OK;
}

int clpv_model_prepare_step(clpv_ctx *ctx, clpv_model *m, clpv_values *v, char *err, size_t n) {
    return clpv_model_update_outputs(ctx, m, v, err, n);
}

void clpv_model_inputs_changed(clpv_model *m) { (void)m; }

size_t clpv_model_internal_len(const clpv_model *m) { return INTERNAL_FIXED + SAMPLE * m->len; }

void clpv_model_internal(const clpv_model *m, double *out) {
    size_t i;
    memcpy(out, m->r, 6 * sizeof(double));
    memcpy(out + 6, m->v, 6 * sizeof(double));
    out[12] = m->last_theta_c;
    out[13] = (double)m->samples;
    out[14] = m->initialized ? 1.0 : 0.0;
    for (i = 0; i < m->len; i++)
        memcpy(out + INTERNAL_FIXED + SAMPLE * i, hist_at(m, i), SAMPLE * sizeof(double));
}

int clpv_model_set_internal(clpv_ctx *ctx, clpv_model *m, const clpv_values *v, const double *s,
                            size_t len, int after_init, char *err, size_t n) {
    char buf[CLPV_NUM];
    sensor sn;
    size_t count, cap;
    double samples, *hist = NULL;
    int initialized;
    (void)after_init; /* the plant's state carries its own initialised flag */
    if (len < INTERNAL_FIXED || (len - INTERNAL_FIXED) % SAMPLE != 0) {
        snprintf(err, n, "plant internal state has 15 + 18 n values (n recorded samples), got %lu",
                 (unsigned long)len);
        return CLPV_ERROR;
    }
    if (s[14] == 0.0) initialized = 0;
    else if (s[14] == 1.0) initialized = 1;
    else {
        snprintf(err, n, "plant internal state: initialised flag %s is neither 0 nor 1", clpv_fmt(buf, s[14]));
        return CLPV_ERROR;
    }
    samples = s[13];
    if (!(samples >= 0.0 && samples == floor(samples) && samples < 9.0e15)) {
        snprintf(err, n, "plant internal state: sample count %s is not a whole number", clpv_fmt(buf, samples));
        return CLPV_ERROR;
    }
    if (initialized) {
        if (read_sensor(v, &sn, err, n) != CLPV_OK) return CLPV_ERROR;
    } else {
        sn.sigma[0] = sn.sigma[1] = 0.0;
        sn.seed = 1;
        sn.delay = 0;
    }
    count = (len - INTERNAL_FIXED) / SAMPLE;
    if (count > sn.delay + 1) {
        snprintf(err, n, "plant internal state holds %lu samples, more than delay_steps + 1 = %lu",
                 (unsigned long)count, (unsigned long)(sn.delay + 1));
        return CLPV_ERROR;
    }
    cap = (sn.delay > 0 || count > 0) ? sn.delay + 1 : 0;
    if (cap > 0) {
        hist = (double *)clpv_alloc(ctx, cap * SAMPLE, sizeof(double));
        if (hist == NULL) {
            snprintf(err, n, "out of memory for the delay line of delay_steps = %lu", (unsigned long)sn.delay);
            return CLPV_ERROR;
        }
        memcpy(hist, s + INTERNAL_FIXED, count * SAMPLE * sizeof(double));
    }
    clpv_release(ctx, m->hist);
    m->hist = hist;
    m->cap = cap;
    m->len = count;
    m->head = 0;
    memcpy(m->r, s, 6 * sizeof(double));
    memcpy(m->v, s + 6, 6 * sizeof(double));
    m->last_theta_c = s[12];
    m->samples = (uint64_t)samples;
    m->sigma[0] = sn.sigma[0];
    m->sigma[1] = sn.sigma[1];
    m->seed = sn.seed;
    m->delay = sn.delay;
    m->p = read_params(v);
    m->c.valid = 0;
    m->initialized = initialized;
    return CLPV_OK;
}
