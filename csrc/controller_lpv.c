/* The gridded LPV controllers (ClusterLpv_LPV1, _LPV2: the paper's heading window; _any_heading:
 * the rotating frame) in C99: the numerics of src/lpv/law.rs (LpvLaw: the measurement, the
 * schedule, the rotating frame), src/lpv/rotating.rs, src/lpv/controller.rs and affine.rs
 * (K(rho) from the precomputed blocks), src/lpv/augmented.rs (the scheduled values),
 * src/lpv/sampled.rs (the exact zero-order-hold step: the exponential's action on the first
 * step after K(rho) changed, the discrete pair formed on the second), src/linalg/expmv.rs,
 * expm.rs, balance.rs and kernels.rs, and the FMU policy of src/models/controller/model.rs,
 * the same algorithms in the same order of operations (compile with -ffp-contract=off).
 *
 * The matrix products that the Rust code hands to nalgebra's gemm (the Pade approximant's
 * powers and the squarings) run there on matrixmultiply's kernel, which on an x86-64 CPU with
 * AVX2 and FMA sums each entry as a chain of fused multiply-adds from k = 0: mm() does the
 * same with C99's fma(). Everything else is the Rust code's plain multiplications and sums.
 *
 * Not here (the exporter refuses, or initialisation says so): the rovers' limits (the
 * allocation and the back-calculation of src/lpv/limited.rs for an LPV law) and the designed
 * anti-windup compensator of the *_limited artifacts. The blocks, the robot transform, the
 * weights and the box are generated from the Rust artifact (clpv_model.h, clpv_model.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "clpv.h"

#define PI 3.14159265358979323846

#define MAXM 4
#define MAXN 16
#define MAXNM 20

enum { AW_NONE = 0, AW_BACK = 1 };
enum { ALLOC_PRIORITY = 1, ALLOC_DIRECTIONAL = 2 };

/* the Jacobian at one rho (src/cluster/mod.rs Jacobian): d, sin and cos of theta_c */
typedef struct {
    double d, s, c;
} jac;

typedef struct {
    double d, rho2;
    int outside;
    double measured_d, measured_rho2;
} schedule;

typedef struct {
    schedule sch;
    double e[6];
    jac j, plant_j;
} measurement;

/* the exponential's buffers (src/linalg/expm.rs Expm, rows top.. of the argument zero) */
typedef struct {
    double a[MAXNM * MAXNM], a2[MAXNM * MAXNM], a4[MAXNM * MAXNM], a6[MAXNM * MAXNM];
    double pow[MAXNM * MAXNM], u[MAXNM * MAXNM], v[MAXNM * MAXNM], w[MAXNM * MAXNM];
    double x[MAXNM * MAXNM];
    double scale[MAXNM], inv_scale[MAXNM];
    double p[MAXN * MAXN], rhs[MAXN * MAXNM];
    double p_v[MAXN * MAXNM], p_w[MAXN * MAXNM], p_pow[MAXN * MAXNM], p_tmp[MAXN * MAXNM];
} expm_ws;

/* the action's buffers (src/linalg/expmv.rs ZohAction) */
typedef struct {
    double bal[MAXNM * MAXNM], top[MAXN * MAXNM];
    double scale[MAXNM], inv_scale[MAXNM];
    double b[MAXNM], f[MAXNM], term[MAXNM], next[MAXNM];
} action_ws;

/* one subsystem: its K(rho) as the controller evaluated it (LpvController's kmats and their
 * values) and its sampled state (sampled.rs Part) */
typedef struct {
    double ak[MAXN * MAXN], bk[MAXN * MAXM], ck[MAXM * MAXN];
    double vals[CLPV_N_VALUES];
    int vals_valid;
    double cv[8 * MAXN];
    double phi[MAXN * MAXN], gam[MAXN * MAXM];
    double x[MAXN], xn[MAXN], e[MAXM];
    double aug[MAXNM * MAXNM];
    expm_ws ex;
    action_ws act;
    int has_zoh, has_acted;
    double zoh_h, acted_h;
} part;

struct clpv_model {
    part p[2];
    /* SampledLpv: the tolerance and the scheduled rho */
    double tol;
    int has_rho;
    double rho_d, rho_2;
    /* LimitedLaw's memory (no limits in C: kept for the FMU state) */
    double xi[12];
    int has_last;
    double last_u[6], last_h;
    int allocation, compensation;
    measurement meas;
    int meas_valid;
    int outside;
};

const size_t clpv_model_size = sizeof(struct clpv_model);

static const unsigned VR_CREF[6] = {CLPV_VR_c_ref_xc, CLPV_VR_c_ref_yc, CLPV_VR_c_ref_theta_c,
                                    CLPV_VR_c_ref_d,  CLPV_VR_c_ref_phi1, CLPV_VR_c_ref_phi2};
static const unsigned VR_C[6] = {CLPV_VR_c_xc, CLPV_VR_c_yc,   CLPV_VR_c_theta_c,
                                 CLPV_VR_c_d,  CLPV_VR_c_phi1, CLPV_VR_c_phi2};
static const unsigned VR_X0[24] = {
    CLPV_VR_x0_1_,  CLPV_VR_x0_2_,  CLPV_VR_x0_3_,  CLPV_VR_x0_4_,  CLPV_VR_x0_5_,
    CLPV_VR_x0_6_,  CLPV_VR_x0_7_,  CLPV_VR_x0_8_,  CLPV_VR_x0_9_,  CLPV_VR_x0_10_,
    CLPV_VR_x0_11_, CLPV_VR_x0_12_, CLPV_VR_x0_13_, CLPV_VR_x0_14_, CLPV_VR_x0_15_,
    CLPV_VR_x0_16_, CLPV_VR_x0_17_, CLPV_VR_x0_18_, CLPV_VR_x0_19_, CLPV_VR_x0_20_,
    CLPV_VR_x0_21_, CLPV_VR_x0_22_, CLPV_VR_x0_23_, CLPV_VR_x0_24_};
static const unsigned VR_UCMD[6] = {CLPV_VR_v_cmd_x1, CLPV_VR_v_cmd_y1, CLPV_VR_v_cmd_theta1,
                                    CLPV_VR_v_cmd_x2, CLPV_VR_v_cmd_y2, CLPV_VR_v_cmd_theta2};
static const unsigned VR_UCL[6] = {CLPV_VR_v_cmd_cluster_xc,   CLPV_VR_v_cmd_cluster_yc,
                                   CLPV_VR_v_cmd_cluster_theta_c, CLPV_VR_v_cmd_cluster_d,
                                   CLPV_VR_v_cmd_cluster_phi1, CLPV_VR_v_cmd_cluster_phi2};
static const unsigned VR_E[6] = {CLPV_VR_e_xc, CLPV_VR_e_yc,   CLPV_VR_e_theta_c,
                                 CLPV_VR_e_d,  CLPV_VR_e_phi1, CLPV_VR_e_phi2};
static const unsigned VR_LIM[4] = {CLPV_VR_v_max_translation, CLPV_VR_v_max_rotation,
                                   CLPV_VR_a_max_translation, CLPV_VR_a_max_rotation};
static const char *const LIM_NAMES[4] = {"v_max_translation", "v_max_rotation",
                                         "a_max_translation", "a_max_rotation"};
static const char *const CL_NAMES[6] = {"xc", "yc", "theta_c", "d", "phi1", "phi2"};
#if CLPV_LPV_ROTATING
static const unsigned VR_V[6] = {CLPV_VR_v_x1, CLPV_VR_v_y1, CLPV_VR_v_theta1,
                                 CLPV_VR_v_x2, CLPV_VR_v_y2, CLPV_VR_v_theta2};
static const char *const ROBOT_NAMES[6] = {"x1", "y1", "theta1", "x2", "y2", "theta2"};
#define RHO2_OUT CLPV_VR_rho_omega
#else
#define RHO2_OUT CLPV_VR_rho_theta_c
#endif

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

static int kin_check(double d, double thc, char *err, size_t n) {
    char a[CLPV_NUM], b[CLPV_NUM];
    if (!isfinite(d) || !isfinite(thc)) {
        snprintf(err, n, "a coordinate is NaN or infinite");
        return CLPV_ERROR;
    }
    if (d < CLPV_D_MIN) {
        snprintf(err, n,
                 "singular formation: half-distance d = %s m is below %s m, so the cluster heading and the Jacobian are undefined",
                 clpv_fmt(a, d), clpv_fmt(b, CLPV_D_MIN));
        return CLPV_ERROR;
    }
    return CLPV_OK;
}

/* Jacobian::at */
static int jac_at(double d, double thc, jac *j, char *err, size_t n) {
    if (kin_check(d, thc, err, n) != CLPV_OK) return CLPV_ERROR;
    j->d = d;
    j->s = sin(thc);
    j->c = cos(thc);
    return CLPV_OK;
}

/* J v (Jacobian::apply: the same terms in the same order) */
static void jac_apply(const jac *j, const double v[6], double out[6]) {
    double s = j->s, c = j->c, d = j->d;
    double a = s / (2.0 * d), b = c / (2.0 * d);
    out[0] = 0.5 * v[0] + 0.5 * v[3];
    out[1] = 0.5 * v[1] + 0.5 * v[4];
    out[2] = -a * v[0] + b * v[1] + a * v[3] + -b * v[4];
    out[3] = 0.5 * c * v[0] + 0.5 * s * v[1] + -0.5 * c * v[3] + -0.5 * s * v[4];
    out[4] = a * v[0] + -b * v[1] + v[2] + -a * v[3] + b * v[4];
    out[5] = a * v[0] + -b * v[1] + -a * v[3] + b * v[4] + v[5];
}

/* J(d, thc) T_v' (augmented.rs transformed_jacobian) as nalgebra's Matrix6 product sums it:
 * column by column, out = J[:, 0] T'[0][j], then out += J[:, k] T'[k][j]; row-major out */
static void transformed_jacobian(double d, double s, double c, double out[36]) {
    double a = s / (2.0 * d), b = c / (2.0 * d);
    const double m[36] = {0.5,     0.0,     0.0, 0.5,      0.0,      0.0, /* */
                          0.0,     0.5,     0.0, 0.0,      0.5,      0.0, /* */
                          -a,      b,       0.0, a,        -b,       0.0, /* */
                          0.5 * c, 0.5 * s, 0.0, -0.5 * c, -0.5 * s, 0.0, /* */
                          a,       -b,      1.0, -a,       b,        0.0, /* */
                          a,       -b,      0.0, -a,       b,        1.0};
    int i, j, k;
    for (j = 0; j < 6; j++) {
        for (i = 0; i < 6; i++) {
            double y = m[i * 6] * clpv_tv_t[j];
            for (k = 1; k < 6; k++) y = m[i * 6 + k] * clpv_tv_t[k * 6 + j] + y;
            out[i * 6 + j] = y;
        }
    }
}

/* ------------------------------------------------------------------------------------------
 * the small kernels (src/linalg/kernels.rs), column-major */

/* c += alpha a b, a of m x k (kernels::mul_add) */
static void mul_add(double *c, double alpha, const double *a, const double *b, unsigned m,
                    unsigned k, unsigned ncols) {
    unsigned j, p, i;
    for (j = 0; j < ncols; j++) {
        for (p = 0; p < k; p++) {
            double f = alpha * b[p + j * k];
            if (f != 0.0)
                for (i = 0; i < m; i++) c[i + j * m] += f * a[i + p * m];
        }
    }
}

/* two accumulators over alternate columns (kernels::accumulate) */
static void accumulate(double *acc0, double *acc1, unsigned mr, const double *a, const double *x,
                       unsigned nx) {
    unsigned pair, k;
    for (pair = 0; 2 * pair + 1 < nx; pair++) {
        const double *cols = a + 2 * pair * mr;
        for (k = 0; k < mr; k++) acc0[k] += cols[k] * x[2 * pair];
        for (k = 0; k < mr; k++) acc1[k] += cols[mr + k] * x[2 * pair + 1];
    }
    if (nx % 2 == 1) {
        unsigned j = nx - 1;
        for (k = 0; k < mr; k++) acc0[k] += a[j * mr + k] * x[j];
    }
}

/* y = a1 x1 + a2 x2 with y of mr (8 or 16) rows (kernels::mat_vec2, its fixed-size path) */
static void mat_vec2(double *y, unsigned mr, const double *a1, const double *x1, unsigned n1,
                     const double *a2, const double *x2, unsigned n2) {
    double acc0[MAXN], acc1[MAXN];
    unsigned k;
    for (k = 0; k < mr; k++) acc0[k] = acc1[k] = 0.0;
    accumulate(acc0, acc1, mr, a1, x1, n1);
    if (n2 > 0) accumulate(acc0, acc1, mr, a2, x2, n2);
    for (k = 0; k < mr; k++) y[k] = acc0[k] + acc1[k];
}

/* c = a b (alpha 1, beta 0) as matrixmultiply's FMA kernel sums it: each entry a chain of
 * fused multiply-adds over k from zero. a: m x k (column stride lda), b: k x n (ldb), c: m x n
 * (ldc) */
static void mm(double *c, unsigned ldc, const double *a, unsigned lda, const double *b,
               unsigned ldb, unsigned m, unsigned k, unsigned n) {
    unsigned i, j, p;
    for (j = 0; j < n; j++) {
        for (i = 0; i < m; i++) {
            double acc = 0.0;
            for (p = 0; p < k; p++) acc = fma(a[i + p * lda], b[p + j * ldb], acc);
            c[i + j * ldc] = acc;
        }
    }
}

/* ------------------------------------------------------------------------------------------
 * balancing (src/linalg/balance.rs) */

static void balance_in_place(unsigned n, double *a, double *scale) {
    int sweep;
    unsigned i, j;
    for (sweep = 0; sweep < 100; sweep++) {
        int converged = 1;
        for (i = 0; i < n; i++) {
            double c = 0.0, r = 0.0, s, f, cc, rr;
            for (j = 0; j < n; j++) {
                if (j != i) {
                    c += fabs(a[j + i * n]);
                    r += fabs(a[i + j * n]);
                }
            }
            if (c == 0.0 || r == 0.0) continue;
            s = c + r;
            f = 1.0;
            cc = c;
            rr = r;
            while (cc < rr / 2.0) {
                cc *= 2.0;
                rr /= 2.0;
                f *= 2.0;
            }
            while (cc >= rr * 2.0) {
                cc /= 2.0;
                rr *= 2.0;
                f /= 2.0;
            }
            if ((cc + rr) < 0.95 * s) {
                converged = 0;
                scale[i] *= f;
                for (j = 0; j < n; j++) {
                    a[i + j * n] /= f;
                    a[j + i * n] *= f;
                }
            }
        }
        if (converged) break;
    }
}

static void balance_warm(unsigned n, const double *src, double *dst, double *scale,
                         double *inv_scale) {
    unsigned i, j;
    int usable = 1;
    for (i = 0; i < n; i++)
        if (!(isfinite(scale[i]) && scale[i] > 0.0)) usable = 0;
    if (!usable)
        for (i = 0; i < n; i++) scale[i] = 1.0;
    for (i = 0; i < n; i++) inv_scale[i] = 1.0 / scale[i];
    for (j = 0; j < n; j++) {
        double sj = scale[j];
        for (i = 0; i < n; i++) dst[i + j * n] = src[i + j * n] * sj * inv_scale[i];
    }
    balance_in_place(n, dst, scale);
    for (i = 0; i < n; i++) inv_scale[i] = 1.0 / scale[i];
}

/* ------------------------------------------------------------------------------------------
 * the exponential (src/linalg/expm.rs) */

static const double PADE3[4] = {120.0, 60.0, 12.0, 1.0};
static const double PADE5[6] = {30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0};
static const double PADE7[8] = {17297280.0, 8648640.0, 1995840.0, 277200.0,
                                25200.0,    1512.0,    56.0,      1.0};
static const double PADE9[10] = {17643225600.0, 8821612800.0, 2075673600.0, 302702400.0,
                                  30270240.0,    2162160.0,    110880.0,     3960.0,
                                  90.0,          1.0};
static const double PADE13[14] = {64764752532480000.0,
                                  32382376266240000.0,
                                  7771770303897600.0,
                                  1187353796428800.0,
                                  129060195264000.0,
                                  10559470521600.0,
                                  670442572800.0,
                                  33522128640.0,
                                  1323241920.0,
                                  40840800.0,
                                  960960.0,
                                  16380.0,
                                  182.0,
                                  1.0};
static const unsigned THETA_DEG[4] = {3, 5, 7, 9};
static const double THETA[4] = {1.495585217958292e-2, 2.539398330063230e-1, 9.504178996162932e-1,
                                2.097847961257068};
#define THETA13 5.371920351148152

static const double *pade(unsigned deg) {
    switch (deg) {
    case 3: return PADE3;
    case 5: return PADE5;
    case 7: return PADE7;
    default: return PADE9;
    }
}

/* gauss_jordan_solve: A X = B in place, A n x n, B n x m; 0 if A is singular */
static int gauss_jordan(unsigned n, unsigned m, double *a, double *b) {
    double l[MAXNM];
    unsigned k, i, j;
    for (k = 0; k < n; k++) {
        unsigned p = k;
        double best = fabs(a[k + k * n]), inv;
        for (i = k + 1; i < n; i++) {
            double v = fabs(a[i + k * n]);
            if (v > best) {
                best = v;
                p = i;
            }
        }
        if (best == 0.0 || !isfinite(best)) return 0;
        if (p != k) {
            for (j = k; j < n; j++) {
                double t = a[k + j * n];
                a[k + j * n] = a[p + j * n];
                a[p + j * n] = t;
            }
            for (j = 0; j < m; j++) {
                double t = b[k + j * n];
                b[k + j * n] = b[p + j * n];
                b[p + j * n] = t;
            }
        }
        inv = 1.0 / a[k + k * n];
        for (i = 0; i < n; i++) l[i] = a[i + k * n];
        l[k] = 0.0;
        for (j = k + 1; j < n + m; j++) {
            double *col = j < n ? a + j * n : b + (j - n) * n;
            double f = col[k] * inv;
            col[k] = f;
            if (f != 0.0)
                for (i = 0; i < n; i++) col[i] -= f * l[i];
        }
    }
    return 1;
}

static void add_scaled(double *dst, const double *src, double c, unsigned len) {
    unsigned k;
    for (k = 0; k < len; k++) dst[k] += c * src[k];
}

static void add_identity(double *dst, double c, unsigned n) {
    unsigned i;
    for (i = 0; i < n; i++) dst[i + i * n] += c;
}

static void even_poly13(double *dst, double *scratch, const double *a6, const double *a4,
                        const double *a2, const double c[7], unsigned n) {
    unsigned k;
    for (k = 0; k < n * n; k++) scratch[k] = 0.0;
    add_scaled(scratch, a6, c[0], n * n);
    add_scaled(scratch, a4, c[1], n * n);
    add_scaled(scratch, a2, c[2], n * n);
    mm(dst, n, a6, n, scratch, n, n, n, n);
    add_scaled(dst, a6, c[3], n * n);
    add_scaled(dst, a4, c[4], n * n);
    add_scaled(dst, a2, c[5], n * n);
    add_identity(dst, c[6], n);
}

/* Expm::pade_top_rows: the argument's rows t.. are zero, balanced in ws->a */
static int pade_top_rows(expm_ws *ws, unsigned n, unsigned t, unsigned deg) {
    const double *b = pade(deg);
    double *vt = ws->p_v, *wt = ws->p_w, *tmp;
    unsigned i, j, k, idx;
    /* at = rows 0..t of a (column stride n) */
    mm(ws->rhs, t, ws->a, n, ws->a, n, t, t, n);
    for (k = 0; k < t * n; k++) vt[k] = wt[k] = 0.0;
    for (i = 0; i < t; i++) {
        vt[i + i * t] = b[0];
        wt[i + i * t] = b[1];
    }
    memcpy(ws->p_pow, ws->rhs, sizeof(double) * t * n);
    k = 2;
    for (;;) {
        for (idx = 0; idx < t * n; idx++) {
            vt[idx] += b[k] * ws->p_pow[idx];
            wt[idx] += b[k + 1] * ws->p_pow[idx];
        }
        if (k + 2 > deg) break;
        mm(ws->p_tmp, t, ws->p_pow, t, ws->rhs, t, t, t, n);
        memcpy(ws->p_pow, ws->p_tmp, sizeof(double) * t * n);
        k += 2;
    }
    tmp = ws->p_tmp;
    mm(tmp, t, ws->a, n, wt, t, t, t, n);
    for (j = t; j < n; j++)
        for (i = 0; i < t; i++) tmp[i + j * t] += b[1] * ws->a[i + j * n];
    for (k = 0; k < t * t; k++) {
        ws->p[k] = vt[k] - tmp[k];
        ws->rhs[k] = vt[k] + tmp[k];
    }
    for (k = t * t; k < t * n; k++) ws->rhs[k] = 2.0 * tmp[k];
    if (!gauss_jordan(t, n, ws->p, ws->rhs)) return 0;
    for (j = 0; j < n; j++) {
        double *col = ws->x + j * n;
        double sj = ws->inv_scale[j];
        for (i = 0; i < t; i++) col[i] = ws->rhs[i + j * t] * ws->scale[i] * sj;
        for (i = t; i < n; i++) col[i] = 0.0;
        if (j >= t) col[j] = 1.0;
    }
    return 1;
}

/* Expm::compute for an argument m (n x n) whose rows t.. are zero (t < n): exp(m) in ws->x;
 * 0 if it is not finite or the denominator is singular */
static int expm_compute(expm_ws *ws, const double *m, unsigned n, unsigned t) {
    double norm = 0.0, sc;
    unsigned i, j, k, squarings = 0;
    const double *b = PADE13;
    for (j = 0; j < n; j++)
        for (i = t; i < n; i++)
            if (m[i + j * n] != 0.0) return 0;
    balance_warm(n, m, ws->a, ws->scale, ws->inv_scale);
    for (j = 0; j < n; j++) {
        double s = 0.0;
        for (i = 0; i < n; i++) s += fabs(ws->a[i + j * n]);
        norm = fmax(norm, s);
    }
    if (!isfinite(norm)) return 0;
    for (k = 0; k < 4; k++)
        if (norm <= THETA[k]) return pade_top_rows(ws, n, t, THETA_DEG[k]);
    /* degree 13 with squaring */
    mm(ws->a2, n, ws->a, n, ws->a, n, n, n, n);
    {
        double q = ceil(log2(norm / THETA13));
        squarings = q > 0.0 ? (unsigned)q : 0u;
    }
    sc = 1.0;
    for (k = 0; k < squarings; k++) sc *= 0.5;
    for (k = 0; k < n * n; k++) ws->a[k] *= sc;
    for (k = 0; k < n * n; k++) ws->a2[k] *= sc * sc;
    mm(ws->a4, n, ws->a2, n, ws->a2, n, n, n, n);
    mm(ws->a6, n, ws->a4, n, ws->a2, n, n, n, n);
    {
        const double cw[7] = {b[13], b[11], b[9], b[7], b[5], b[3], b[1]};
        const double cv[7] = {b[12], b[10], b[8], b[6], b[4], b[2], b[0]};
        even_poly13(ws->w, ws->pow, ws->a6, ws->a4, ws->a2, cw, n);
        mm(ws->u, n, ws->a, n, ws->w, n, n, n, n);
        even_poly13(ws->v, ws->pow, ws->a6, ws->a4, ws->a2, cv, n);
    }
    for (k = 0; k < n * n; k++) {
        ws->w[k] = ws->v[k] - ws->u[k];
        ws->x[k] = ws->v[k] + ws->u[k];
    }
    for (j = 0; j < t; j++)
        for (i = 0; i < t; i++) ws->p[i + j * t] = ws->w[i + j * n];
    for (j = 0; j < n; j++)
        for (i = 0; i < t; i++) ws->rhs[i + j * t] = ws->x[i + j * n];
    for (j = t; j < n; j++)
        for (i = 0; i < t; i++) ws->rhs[i + j * t] -= ws->w[i + j * n];
    if (!gauss_jordan(t, n, ws->p, ws->rhs)) return 0;
    for (j = 0; j < n; j++) {
        for (i = 0; i < t; i++) ws->x[i + j * n] = ws->rhs[i + j * t];
        for (i = t; i < n; i++) ws->x[i + j * n] = 0.0;
    }
    for (j = t; j < n; j++) ws->x[j + j * n] = 1.0;
    for (k = 0; k < squarings; k++) {
        mm(ws->pow, n, ws->x, n, ws->x, n, n, n, n);
        memcpy(ws->x, ws->pow, sizeof(double) * n * n);
    }
    for (j = 0; j < n; j++) {
        double sj = 1.0 / ws->scale[j];
        for (i = 0; i < n; i++) ws->x[i + j * n] *= ws->scale[i] * sj;
    }
    return 1;
}

/* ------------------------------------------------------------------------------------------
 * the exponential's action (src/linalg/expmv.rs) */

static const unsigned ACT_DEG[35] = {1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12,
                                     13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
                                     25, 26, 27, 28, 29, 30, 35, 40, 45, 50, 55};
static const double ACT_THETA[35] = {
    2.29e-16, 2.58e-8, 1.39e-5, 3.40e-4, 2.40e-3, 9.07e-3, 2.38e-2, 5.00e-2, 8.96e-2,
    1.44e-1,  2.14e-1, 3.00e-1, 4.00e-1, 5.14e-1, 6.41e-1, 7.81e-1, 9.31e-1, 1.09,
    1.26,     1.44,    1.62,    1.82,    2.01,    2.22,    2.43,    2.64,    2.86,
    3.08,     3.31,    3.54,    4.70,    6.00,    7.20,    8.50,    9.90};
#define MAX_PRODUCTS 120.0

enum { ACT_OK = 0, ACT_TOO_COSTLY = 1, ACT_NOT_FINITE = 2, ACT_RESULT_NOT_FINITE = 3 };

/* degree_and_substeps: (m, s) minimising m s (the smallest m among equals); (0, 0) for 0 */
static void degree_and_substeps(double norm, double *deg, double *subs) {
    double best = 18446744073709551616.0, bm = 0.0, bs = 0.0;
    int k;
    if (norm == 0.0) {
        *deg = *subs = 0.0;
        return;
    }
    for (k = 0; k < 35; k++) {
        double s = fmax(ceil(norm / ACT_THETA[k]), 1.0);
        double cost = (double)ACT_DEG[k] * s;
        if (cost < best) {
            best = cost < 18446744073709551616.0 ? floor(cost) : 18446744073709551616.0;
            bm = (double)ACT_DEG[k];
            bs = s;
        }
    }
    *deg = bm;
    *subs = bs;
}

static double inf_norm(const double *v, unsigned n) {
    double m = 0.0;
    unsigned k;
    for (k = 0; k < n; k++) m = fmax(m, fabs(v[k]));
    return m;
}

/* ZohAction::apply: x_next = Phi x + Gamma e for aug = [A h  B h; 0 0] (n states, m inputs) */
static int action_apply(action_ws *ws, const double *aug, unsigned n, unsigned m,
                        const double *x, const double *e, double *x_next) {
    unsigned nm = n + m, i, j, sub, deg_u, s_u;
    double norm = 0.0, degd, sd, tol = 1.1102230246251565e-16, inv_s;
    for (i = 0; i < nm * nm; i++)
        if (!isfinite(aug[i])) return ACT_NOT_FINITE;
    for (i = 0; i < n; i++)
        if (!isfinite(x[i])) return ACT_NOT_FINITE;
    for (i = 0; i < m; i++)
        if (!isfinite(e[i])) return ACT_NOT_FINITE;
    balance_warm(nm, aug, ws->bal, ws->scale, ws->inv_scale);
    for (j = 0; j < nm; j++) {
        double s = 0.0;
        for (i = 0; i < n; i++) {
            ws->top[i + j * n] = ws->bal[i + j * nm];
            s += fabs(ws->top[i + j * n]);
        }
        norm = fmax(norm, s);
    }
    degree_and_substeps(norm, &degd, &sd);
    if (degd * sd > MAX_PRODUCTS) return ACT_TOO_COSTLY;
    deg_u = (unsigned)degd;
    s_u = (unsigned)sd;
    for (i = 0; i < n; i++) ws->b[i] = x[i] * ws->inv_scale[i];
    for (i = 0; i < m; i++) ws->b[n + i] = e[i] * ws->inv_scale[n + i];
    inv_s = 1.0 / sd;
    for (sub = 0; sub < s_u; sub++) {
        double c1;
        memcpy(ws->f, ws->b, sizeof(double) * nm);
        memcpy(ws->term, ws->b, sizeof(double) * nm);
        c1 = inf_norm(ws->b, n);
        for (j = 1; j <= deg_u; j++) {
            unsigned used = j == 1 ? nm : n;
            double c = inv_s / (double)j, c2;
            for (i = 0; i < used; i++) ws->term[i] *= c;
            mat_vec2(ws->next, n, ws->top, ws->term, used, NULL, NULL, 0);
            memcpy(ws->term, ws->next, sizeof(double) * n);
            for (i = n; i < nm; i++) ws->term[i] = 0.0;
            for (i = 0; i < n; i++) ws->f[i] += ws->next[i];
            c2 = inf_norm(ws->next, n);
            if (c1 + c2 <= tol * inf_norm(ws->f, n)) break;
            c1 = c2;
        }
        memcpy(ws->b, ws->f, sizeof(double) * n);
    }
    for (i = 0; i < n; i++)
        if (!isfinite(ws->b[i])) return ACT_RESULT_NOT_FINITE;
    for (i = 0; i < n; i++) x_next[i] = ws->b[i] * ws->scale[i];
    return ACT_OK;
}

/* ------------------------------------------------------------------------------------------
 * K(rho) (src/lpv/controller.rs evaluate_parts, affine.rs, augmented.rs subsystem_values) */

static void weight_ss(const double *w, double d, double *a, double *c, double *dd) {
    double p = w[4] + w[5] * d, n1 = w[0] + w[1] * d, n0 = w[2] + w[3] * d;
    *a = -p;
    *c = n0 - n1 * p;
    *dd = n1;
}

static void subsystem_values(const clpv_lpv_part *q, const double jt[36], double d, double rho2,
                             double v[CLPV_N_VALUES]) {
    unsigned r, c, m = q->m;
    for (r = 0; r < CLPV_N_VALUES; r++) v[r] = 0.0;
    for (c = 0; c < m; c++)
        for (r = 0; r < m; r++) v[r + c * m] = jt[q->rows[r] * 6 + q->cols[c]];
    weight_ss(clpv_lpv_weights, d, &v[CLPV_VALUE_W1], &v[CLPV_VALUE_W1 + 1],
              &v[CLPV_VALUE_W1 + 2]);
    weight_ss(clpv_lpv_weights + 6, d, &v[CLPV_VALUE_W2], &v[CLPV_VALUE_W2 + 1],
              &v[CLPV_VALUE_W2 + 2]);
#if CLPV_LPV_ROTATING
    v[CLPV_VALUE_OMEGA] = rho2;
#else
    (void)rho2;
    v[CLPV_VALUE_OMEGA] = 0.0;
#endif
}

static void axpy(double *y, double alpha, const double *x, unsigned len) {
    unsigned k;
    for (k = 0; k < len; k++) y[k] += alpha * x[k];
}

/* AffineK::evaluate; CLPV_ERROR if a value outside the blocks moved (the Rust runtime then
 * evaluates the formula, which the C numerics do not have) */
static int affine_evaluate(const clpv_lpv_part *q, const double *v, part *p, char *err, size_t n) {
    unsigned k, nn = q->n * q->n, mn = q->m * q->n;
    char a[CLPV_NUM], b[CLPV_NUM];
    for (k = 0; k < q->n_fixed; k++) {
        unsigned f = q->fixed[k];
        if (v[f] != q->v0[f]) {
            snprintf(err, n,
                     "scheduled value %u of the %s subsystem is %s, not %s: it lies outside K(rho)'s precomputed blocks, and the C numerics have no controller formula to fall back on",
                     f, q->name, clpv_fmt(a, v[f]), clpv_fmt(b, q->v0[f]));
            return CLPV_ERROR;
        }
    }
    memcpy(p->ak, q->ak0, sizeof(double) * nn);
    memcpy(p->ck, q->ck0, sizeof(double) * mn);
    memcpy(p->bk, q->bk, sizeof(double) * mn);
    for (k = 0; k < q->n_a; k++) {
        double dk = v[q->a_k[k]] - q->v0[q->a_k[k]];
        if (dk != 0.0) axpy(p->ak, dk, q->a_p + k * nn, nn);
    }
    for (k = 0; k < q->n_c; k++) {
        double dl = v[q->c_l[k]] - q->v0[q->c_l[k]];
        if (dl != 0.0) {
            axpy(p->ak, dl, q->c_ll + k * nn, nn);
            axpy(p->ck, dl, q->c_gl + k * mn, mn);
        }
    }
    for (k = 0; k < q->n_q; k++) {
        double dd = (v[q->q_l[k]] - q->v0[q->q_l[k]]) * (v[q->q_l2[k]] - q->v0[q->q_l2[k]]);
        if (dd != 0.0) axpy(p->ak, dd, q->q + k * nn, nn);
    }
    return CLPV_OK;
}

/* SampledLpv::schedule: re-evaluates K(rho) if rho moved beyond the tolerance */
static int lpv_schedule(clpv_model *mo, double d, double rho2, char *err, size_t n) {
    double jt[36], vals[CLPV_N_VALUES];
    int k, changed[2];
    if (mo->has_rho) {
#if CLPV_LPV_ROTATING
        double dr = fabs(rho2 - mo->rho_2);
#else
        double dr = fabs(wrap_angle(rho2 - mo->rho_2));
#endif
        if (fabs(d - mo->rho_d) <= mo->tol * mo->rho_d && dr <= mo->tol) return CLPV_OK;
    }
    {
        char kin[400];
#if CLPV_LPV_ROTATING
        const double th = 0.0;
#else
        const double th = rho2;
#endif
        if (kin_check(d, th, kin, sizeof kin) != CLPV_OK) {
            snprintf(err, n, "K(rho) cannot be evaluated: %s", kin);
            return CLPV_ERROR;
        }
        transformed_jacobian(d, sin(th), cos(th), jt);
    }
    for (k = 0; k < 2; k++) {
        const clpv_lpv_part *q = &clpv_lpv_parts[k];
        part *p = &mo->p[k];
        subsystem_values(q, jt, d, rho2, vals);
        changed[k] = 1;
        if (p->vals_valid) {
            unsigned i;
            for (i = 0; i < CLPV_N_VALUES; i++)
                if (vals[i] != p->vals[i]) break;
            changed[k] = i < CLPV_N_VALUES; /* as [f64; 23] == */
        }
        if (changed[k]) {
            if (affine_evaluate(q, vals, p, err, n) != CLPV_OK) return CLPV_ERROR;
            memcpy(p->vals, vals, sizeof vals);
            p->vals_valid = 1;
        }
    }
    for (k = 0; k < 2; k++) {
        if (changed[k]) {
            const clpv_lpv_part *q = &clpv_lpv_parts[k];
            part *p = &mo->p[k];
            unsigned i;
            for (i = 0; i < 8 * q->n; i++) p->cv[i] = 0.0;
            mul_add(p->cv, 1.0, q->tv, p->ck, 8, q->m, q->n);
            p->has_zoh = p->has_acted = 0;
        }
    }
    mo->has_rho = 1;
    mo->rho_d = d;
    mo->rho_2 = rho2;
    return CLPV_OK;
}

/* SampledLpv::output: v_cmd = T_v' C_K x_K (8 rows, the last two zero) */
static void lpv_output(const clpv_model *mo, double out[6]) {
    double v[8];
    int k;
    mat_vec2(v, 8, mo->p[0].cv, mo->p[0].x, clpv_lpv_parts[0].n, mo->p[1].cv, mo->p[1].x,
             clpv_lpv_parts[1].n);
    for (k = 0; k < 6; k++) out[k] = v[k];
}

static void augmented_argument(double *aug, const double *a, const double *b, unsigned n,
                               unsigned m, double h) {
    unsigned nm = n + m, i, j;
    for (j = 0; j < nm; j++) {
        const double *src = j < n ? a + j * n : b + (j - n) * n;
        for (i = 0; i < n; i++) aug[i + j * nm] = src[i] * h;
        for (i = n; i < nm; i++) aug[i + j * nm] = 0.0;
    }
}

/* Part::discretise (zoh_with): Phi, Gamma of K over h */
static int discretise(part *p, unsigned n, unsigned m, double h) {
    unsigned nm = n + m, i, j;
    int ok = 1;
    augmented_argument(p->aug, p->ak, p->bk, n, m, h);
    if (!expm_compute(&p->ex, p->aug, nm, n)) {
        ok = 0;
    } else {
        for (j = 0; j < n; j++)
            for (i = 0; i < n; i++) p->phi[i + j * n] = p->ex.x[i + j * nm];
        for (j = 0; j < m; j++)
            for (i = 0; i < n; i++) p->gam[i + j * n] = p->ex.x[i + (n + j) * nm];
        for (i = 0; i < n * n; i++)
            if (!isfinite(p->phi[i])) ok = 0;
        for (i = 0; i < n * m; i++)
            if (!isfinite(p->gam[i])) ok = 0;
    }
    p->has_zoh = ok;
    p->zoh_h = h;
    return ok;
}

/* SampledLpv::step: advances the state over h with the error e held; on CLPV_ERROR the state
 * is as it was */
static int lpv_step(clpv_model *mo, const double e[6], double h, char *err, size_t n) {
    char a[CLPV_NUM];
    int k;
    unsigned i;
    if (!mo->has_rho) {
        snprintf(err, n, "step before the controller was scheduled");
        return CLPV_ERROR;
    }
    if (!(isfinite(h) && h > 0.0)) {
        snprintf(err, n, "step size %s must be positive and finite", clpv_fmt(a, h));
        return CLPV_ERROR;
    }
    for (k = 0; k < 6; k++) {
        if (!isfinite(e[k])) {
            snprintf(err, n, "tracking error %s is not finite", clpv_fmt(a, e[k]));
            return CLPV_ERROR;
        }
    }
    for (k = 0; k < 2; k++) {
        const clpv_lpv_part *q = &clpv_lpv_parts[k];
        part *p = &mo->p[k];
        unsigned nn = q->n, m = q->m;
        for (i = 0; i < m; i++) p->e[i] = e[q->rows[i]];
        if (!(p->has_zoh && p->zoh_h == h) && !(p->has_acted && p->acted_h == h)) {
            int r;
            augmented_argument(p->aug, p->ak, p->bk, nn, m, h);
            r = action_apply(&p->act, p->aug, nn, m, p->x, p->e, p->xn);
            if (r == ACT_OK) {
                p->has_acted = 1;
                p->acted_h = h;
                continue;
            }
            if (r == ACT_NOT_FINITE) {
                snprintf(err, n, "the discretisation over h = %s s is not finite", clpv_fmt(a, h));
                return CLPV_ERROR;
            }
            if (r == ACT_RESULT_NOT_FINITE) {
                snprintf(err, n, "the controller state left the finite range");
                return CLPV_ERROR;
            }
        }
        if (!(p->has_zoh && p->zoh_h == h)) {
            if (!discretise(p, nn, m, h)) {
                snprintf(err, n, "the discretisation over h = %s s is not finite", clpv_fmt(a, h));
                return CLPV_ERROR;
            }
        }
        mat_vec2(p->xn, nn, p->phi, p->x, nn, p->gam, p->e, m);
    }
    for (k = 0; k < 2; k++)
        for (i = 0; i < clpv_lpv_parts[k].n; i++)
            if (!isfinite(mo->p[k].xn[i])) {
                snprintf(err, n, "the controller state left the finite range");
                return CLPV_ERROR;
            }
    for (k = 0; k < 2; k++) {
        double t[MAXN];
        unsigned nn = clpv_lpv_parts[k].n;
        memcpy(t, mo->p[k].x, sizeof(double) * nn);
        memcpy(mo->p[k].x, mo->p[k].xn, sizeof(double) * nn);
        memcpy(mo->p[k].xn, t, sizeof(double) * nn);
    }
    return CLPV_OK;
}

/* SampledLpv::undo_step */
static void lpv_undo_step(clpv_model *mo) {
    int k;
    for (k = 0; k < 2; k++) {
        double t[MAXN];
        unsigned nn = clpv_lpv_parts[k].n;
        memcpy(t, mo->p[k].x, sizeof(double) * nn);
        memcpy(mo->p[k].x, mo->p[k].xn, sizeof(double) * nn);
        memcpy(mo->p[k].xn, t, sizeof(double) * nn);
    }
}

/* ------------------------------------------------------------------------------------------
 * the law (src/lpv/law.rs LpvLaw, src/lpv/rotating.rs) */

static double clamp(double x, double lo, double hi) {
    if (x < lo) return lo;
    if (x > hi) return hi;
    return x;
}

#if CLPV_LPV_ROTATING
/* turns the pair (i, j) of v by the angle whose (sin, cos) is (s, c) */
static void rotate(double v[6], int i, int j, double s, double c) {
    double x = v[i], y = v[j];
    v[i] = c * x - s * y;
    v[j] = s * x + c * y;
}

/* law::schedule_rate */
static schedule schedule_rate(double d, double omega, double tol) {
    schedule s;
    double dd = clamp(d, CLPV_BOX_D_MIN, CLPV_BOX_D_MAX);
    double side = CLPV_BOX_D_MAX - CLPV_BOX_D_MIN;
    double w = clamp(omega, CLPV_BOX_RHO2_MIN, CLPV_BOX_RHO2_MAX);
    double w_side = fmax(CLPV_BOX_RHO2_MAX - CLPV_BOX_RHO2_MIN, 0.0);
    s.d = dd;
    s.rho2 = w;
    s.outside = fabs(dd - d) > tol * side || fabs(w - omega) > tol * w_side;
    s.measured_d = d;
    s.measured_rho2 = omega;
    return s;
}
#else
/* law::schedule: d clamped, the heading clamped into its window around the circle */
static schedule schedule_of(double d, double theta_c, double tol) {
    schedule s;
    double dd = clamp(d, CLPV_BOX_D_MIN, CLPV_BOX_D_MAX);
    double side = CLPV_BOX_D_MAX - CLPV_BOX_D_MIN, t, t_out = 0.0, t_side;
    double lo = CLPV_BOX_RHO2_MIN, hi = CLPV_BOX_RHO2_MAX;
    int d_out = fabs(dd - d) > tol * side;
    if (hi - lo >= 2.0 * PI - 1e-12) {
        t = theta_c;
    } else {
        double x = fmod(theta_c - lo, 2.0 * PI), width = hi - lo;
        if (x < 0.0) x += 2.0 * PI;
        if (x <= width) {
            t = lo + x;
        } else {
            double above = x - width, below = 2.0 * PI - x;
            if (above <= below) {
                t = hi;
                t_out = above;
            } else {
                t = lo;
                t_out = below;
            }
        }
    }
    t_side = hi - lo > 0.0 ? hi - lo : 0.0;
    s.d = dd;
    s.rho2 = t;
    s.outside = d_out || t_out > tol * t_side;
    s.measured_d = d;
    s.measured_rho2 = theta_c;
    return s;
}
#endif

static int read_inputs(const clpv_values *v, double r[6], double c[6], double vel[6], char *err,
                       size_t n) {
    char buf[CLPV_NUM];
    int k;
    for (k = 0; k < 6; k++) {
        r[k] = v->real[VR_CREF[k]];
        c[k] = v->real[VR_C[k]];
        vel[k] = 0.0;
        if (!isfinite(r[k])) {
            snprintf(err, n, "input c_ref.%s = %s is not finite", CL_NAMES[k], clpv_fmt(buf, r[k]));
            return CLPV_ERROR;
        }
        if (!isfinite(c[k])) {
            snprintf(err, n, "input c.%s = %s is not finite", CL_NAMES[k], clpv_fmt(buf, c[k]));
            return CLPV_ERROR;
        }
    }
#if CLPV_LPV_ROTATING
    for (k = 0; k < 6; k++) {
        vel[k] = v->real[VR_V[k]];
        if (!isfinite(vel[k])) {
            snprintf(err, n, "input v.%s = %s is not finite", ROBOT_NAMES[k], clpv_fmt(buf, vel[k]));
            return CLPV_ERROR;
        }
    }
#endif
    return CLPV_OK;
}

/* LpvLaw::measure: the schedule (re-evaluating K(rho) if rho moved), the wrapped error and the
 * Jacobians */
static int measure(clpv_model *mo, const clpv_values *v, measurement *m, char *err, size_t n) {
    double r[6], c[6], vel[6];
    int k;
    if (read_inputs(v, r, c, vel, err, n) != CLPV_OK) return CLPV_ERROR;
    {
        double d = c[3], th = c[2], tol = v->real[CLPV_VR_box_tolerance];
#if CLPV_LPV_ROTATING
        char kin[400];
        double jv[6];
        if (jac_at(fmax(d, CLPV_PI_D_MIN), th, &m->plant_j, kin, sizeof kin) != CLPV_OK) {
            snprintf(err, n, "the heading rate cannot be measured: %s", kin);
            return CLPV_ERROR;
        }
        jac_apply(&m->plant_j, vel, jv);
        m->sch = schedule_rate(d, jv[2], tol);
        if (kin_check(m->sch.d, 0.0, err, n) != CLPV_OK) return CLPV_ERROR;
        m->j = m->plant_j;
        m->j.d = m->sch.d;
#else
        m->sch = schedule_of(d, th, tol);
        if (jac_at(m->sch.d, m->sch.rho2, &m->j, err, n) != CLPV_OK) return CLPV_ERROR;
        if (m->sch.d == d && m->sch.rho2 == th) {
            m->plant_j = m->j;
        } else if (jac_at(fmax(d, CLPV_PI_D_MIN), th, &m->plant_j, err, n) != CLPV_OK) {
            return CLPV_ERROR;
        }
#endif
    }
    if (lpv_schedule(mo, m->sch.d, m->sch.rho2, err, n) != CLPV_OK) return CLPV_ERROR;
    for (k = 0; k < 6; k++) {
        m->e[k] = r[k] - c[k];
        if (clpv_cluster_is_angle[k]) m->e[k] = wrap_angle(m->e[k]);
    }
    return CLPV_OK;
}

/* LpvLaw::command: the world-frame robot command of the state */
static void command(const clpv_model *mo, const measurement *m, double u[6]) {
    lpv_output(mo, u);
#if CLPV_LPV_ROTATING
    rotate(u, 0, 1, m->j.s, m->j.c);
    rotate(u, 3, 4, m->j.s, m->j.c);
#else
    (void)m;
#endif
}

/* LpvLaw::step */
static int law_step(clpv_model *mo, const measurement *m, double h, char *err, size_t n) {
    double e[6];
    memcpy(e, m->e, sizeof e);
#if CLPV_LPV_ROTATING
    rotate(e, 0, 1, -m->j.s, m->j.c);
#endif
    return lpv_step(mo, e, h, err, n);
}

/* ------------------------------------------------------------------------------------------
 * the FMU policy (src/models/controller/model.rs) */

static int write_outputs(const clpv_model *mo, const measurement *m, clpv_values *v, char *err,
                         size_t n) {
    double u[6], vcl[6];
    int k;
    command(mo, m, u);
    jac_apply(&m->j, u, vcl);
    for (k = 0; k < 6; k++) {
        if (!(isfinite(u[k]) && isfinite(vcl[k]))) {
            snprintf(err, n, "the controller output is not finite");
            return CLPV_ERROR;
        }
    }
    for (k = 0; k < 6; k++) {
        v->real[VR_UCMD[k]] = u[k];
        v->real[VR_UCL[k]] = vcl[k];
        v->real[VR_E[k]] = m->e[k];
    }
    v->real[CLPV_VR_rho_d] = m->sch.d;
    v->real[RHO2_OUT] = m->sch.rho2;
    v->real[CLPV_VR_command_scale_shape] = 1.0;
    v->real[CLPV_VR_command_scale_pose] = 1.0;
    v->boolean[CLPV_VR_out_of_design] = m->sch.outside;
    return CLPV_OK;
}

/* measures the inputs and writes every output; on CLPV_ERROR the values are as they were */
static int evaluate(clpv_model *mo, clpv_values *v, char *err, size_t n) {
    measurement m;
    mo->meas_valid = 0;
    if (measure(mo, v, &m, err, n) != CLPV_OK) return CLPV_ERROR;
    {
        clpv_values out = *v;
        if (write_outputs(mo, &m, &out, err, n) != CLPV_OK) return CLPV_ERROR;
        *v = out;
    }
    mo->meas = m;
    mo->meas_valid = 1;
    return CLPV_OK;
}

static void outside_message(const schedule *s, char *buf, size_t n) {
    char a[CLPV_NUM], b[CLPV_NUM];
    snprintf(buf, n,
             "measured rho = (d = %.6f m, %s = %.6f %s) is outside the box the design's guarantee covers (d in [%s, %s] m, %s in [%.4f, %.4f] %s)",
             s->measured_d, CLPV_SECOND_NAME, s->measured_rho2, CLPV_SECOND_UNIT,
             clpv_fmt(a, CLPV_BOX_D_MIN), clpv_fmt(b, CLPV_BOX_D_MAX), CLPV_SECOND_NAME,
             CLPV_BOX_RHO2_MIN, CLPV_BOX_RHO2_MAX, CLPV_SECOND_UNIT);
}

/* Limits::validated, Allocation::from_code, Compensation::from_code; the C numerics have no
 * rovers' limits for an LPV law, so a limit other than 0 is refused */
static int configure(const clpv_values *v, clpv_model *mo, char *err, size_t n) {
    char a[CLPV_NUM];
    int k, code;
    for (k = 0; k < 4; k++) {
        double x = v->real[VR_LIM[k]];
        if (!(isfinite(x) && x >= 0.0)) {
            snprintf(err, n, "parameter %s = %s must be finite and >= 0 (0: no limit)", LIM_NAMES[k],
                     clpv_fmt(a, x));
            return CLPV_ERROR;
        }
    }
    code = v->integer[CLPV_VR_allocation];
    if (code != ALLOC_PRIORITY && code != ALLOC_DIRECTIONAL) {
        snprintf(err, n,
                 "parameter allocation = %d must be 1 (shape before pose) or 2 (directional, one factor)",
                 code);
        return CLPV_ERROR;
    }
    mo->allocation = code;
    code = v->integer[CLPV_VR_anti_windup];
    if (code == 2 && !CLPV_DESIGNED_AW) {
        snprintf(err, n,
                 "parameter anti_windup = 2 (the designed compensator) needs an artifact synthesised with [limits] in its design file; this one has none: use 1 (back-calculation) or 0");
        return CLPV_ERROR;
    }
    if (code != AW_NONE && code != AW_BACK) {
        snprintf(err, n,
                 "parameter anti_windup = %d must be 0 (none), 1 (back-calculation) or 2 (the designed compensator)",
                 code);
        return CLPV_ERROR;
    }
    mo->compensation = code;
    for (k = 0; k < 4; k++) {
        double x = v->real[VR_LIM[k]];
        if (x != 0.0) {
            snprintf(err, n,
                     "parameter %s = %s: the C build of the LPV controller %s does not apply the rovers' limits yet (the allocation and the anti-windup of an LPV law run in the Rust runtime only, binaries/linux64); leave the four limits at 0",
                     LIM_NAMES[k], clpv_fmt(a, x), CLPV_MODEL_IDENTIFIER);
            return CLPV_ERROR;
        }
    }
    return CLPV_OK;
}

/* ------------------------------------------------------------------------------------------
 * the model interface (clpv.h) */

static void reset_law(clpv_model *m) {
    int k;
    for (k = 0; k < 2; k++) {
        unsigned i;
        for (i = 0; i < MAXNM; i++) m->p[k].ex.scale[i] = m->p[k].act.scale[i] = 1.0;
    }
}

void clpv_model_fresh(clpv_model *m) {
    memset(m, 0, sizeof *m);
    m->tol = 1e-4;
    reset_law(m);
}

void clpv_model_release(clpv_ctx *ctx, clpv_model *m) {
    (void)ctx;
    (void)m;
}

int clpv_model_copy(clpv_ctx *ctx, clpv_model *dst, const clpv_model *src) {
    (void)ctx;
    memcpy(dst, src, sizeof *dst);
    return CLPV_OK;
}

void clpv_model_inputs_changed(clpv_model *m) { m->meas_valid = 0; }

/* SampledLpv::set_state: x of 24 values (checked by the caller) */
static void set_state(clpv_model *m, const double *x) {
    int k;
    unsigned i, off = 0;
    for (k = 0; k < 2; k++)
        for (i = 0; i < clpv_lpv_parts[k].n; i++) m->p[k].x[i] = x[off++];
    m->has_rho = 0; /* forget_schedule */
    for (k = 0; k < 12; k++) m->xi[k] = 0.0;
    m->has_last = 0;
}

int clpv_model_initialize(clpv_ctx *ctx, clpv_model *m, clpv_values *v, char *err, size_t n) {
    char a[CLPV_NUM], msg[1024], w[1400];
    double x0[24], tol, bt;
    int k, code;
    tol = v->real[CLPV_VR_rho_tolerance];
    if (!(tol >= 0.0 && tol <= 0.1)) {
        snprintf(err, n, "parameter rho_tolerance = %s must be in [0, 0.1]", clpv_fmt(a, tol));
        return CLPV_ERROR;
    }
    m->tol = tol;
    m->has_rho = 0;
    for (k = 0; k < 24; k++) {
        x0[k] = v->real[VR_X0[k]];
        if (!isfinite(x0[k])) {
            snprintf(err, n, "parameters x0: controller state value %s is not finite",
                     clpv_fmt(a, x0[k]));
            return CLPV_ERROR;
        }
    }
    set_state(m, x0);
    bt = v->real[CLPV_VR_box_tolerance];
    if (!(bt >= CLPV_MIN_box_tolerance && bt <= CLPV_MAX_box_tolerance)) {
        char lo[CLPV_NUM], hi[CLPV_NUM];
        snprintf(err, n, "parameter box_tolerance = %s must be in [%s, %s]", clpv_fmt(a, bt),
                 clpv_fmt(lo, CLPV_MIN_box_tolerance), clpv_fmt(hi, CLPV_MAX_box_tolerance));
        return CLPV_ERROR;
    }
    if (configure(v, m, err, n) != CLPV_OK) return CLPV_ERROR;
    code = v->integer[CLPV_VR_out_of_design_status];
    if (code < 0 || code > 2) {
        snprintf(err, n,
                 "parameter out_of_design_status = %d must be 0 (OK), 1 (Warning) or 2 (Discard)", code);
        return CLPV_ERROR;
    }
    m->outside = 0;
    if (evaluate(m, v, err, n) != CLPV_OK) return CLPV_ERROR;
    if (m->meas.sch.outside) {
        char b[CLPV_NUM], c[CLPV_NUM];
        outside_message(&m->meas.sch, msg, sizeof msg);
        if (v->boolean[CLPV_VR_strict_scheduling]) {
            snprintf(err, n, "%s (strict_scheduling)", msg);
            return CLPV_ERROR;
        }
        snprintf(w, sizeof w, "at initialisation: %s; clamped to (d = %s, %s = %s)", msg,
                 clpv_fmt(b, m->meas.sch.d), CLPV_SECOND_NAME, clpv_fmt(c, m->meas.sch.rho2));
        clpv_warn(ctx, w);
        m->outside = 1;
    }
    return CLPV_OK;
}

int clpv_model_update_outputs(clpv_ctx *ctx, clpv_model *m, clpv_values *v, char *err, size_t n) {
    (void)ctx;
    return evaluate(m, v, err, n);
}

int clpv_model_prepare_step(clpv_ctx *ctx, clpv_model *m, clpv_values *v, char *err, size_t n) {
    (void)ctx;
    m->meas_valid = 0;
    if (measure(m, v, &m->meas, err, n) != CLPV_OK) return CLPV_ERROR;
    m->meas_valid = 1;
    return CLPV_OK;
}

int clpv_model_do_step(clpv_ctx *ctx, clpv_model *m, clpv_values *v, double t, double h,
                       char *err, size_t n) {
    measurement me;
    int status = CLPV_OK;
    if (!m->meas_valid && evaluate(m, v, err, n) != CLPV_OK) return CLPV_ERROR;
    me = m->meas;
    if (me.sch.outside) {
        char msg[1024], w[1500];
        outside_message(&me.sch, msg, sizeof msg);
        if (v->boolean[CLPV_VR_strict_scheduling]) {
            snprintf(err, n, "%s (strict_scheduling)", msg);
            return CLPV_ERROR;
        }
        if (!m->outside) {
            snprintf(w, sizeof w,
                     "t = %.6f: %s; scheduling clamped to (d = %.6f, %s = %.6f) until it returns", t,
                     msg, me.sch.d, CLPV_SECOND_NAME, me.sch.rho2);
            clpv_warn(ctx, w);
            switch (v->integer[CLPV_VR_out_of_design_status]) {
            case 1: status = CLPV_WARNING; break;
            case 2: return CLPV_DISCARD; /* the step is not taken */
            default: status = CLPV_OK;
            }
        }
    }
    if (law_step(m, &me, h, err, n) != CLPV_OK) return CLPV_ERROR;
    /* the outputs at t + h with the inputs of the step: only the state moved */
    if (write_outputs(m, &me, v, err, n) != CLPV_OK) {
        char ignored[8];
        lpv_undo_step(m);
        (void)write_outputs(m, &me, v, ignored, sizeof ignored);
        return CLPV_ERROR;
    }
    m->outside = me.sch.outside;
    return status;
}

/* [x (24), scheduled rho (2, NaN: none), each part's step record (2, NaN: none), anti-windup
 * deviation (12), last command (6) and its step (NaN: none), outside flag]: the Rust
 * internal_state() of ControllerModel (law state, SampledLpv and LimitedLaw memory, flag) */
#define INTERNAL_LEN 48

size_t clpv_model_internal_len(const clpv_model *m) {
    (void)m;
    return INTERNAL_LEN;
}

void clpv_model_internal(const clpv_model *m, double *out) {
    int k;
    unsigned i, off = 0;
    for (k = 0; k < 2; k++)
        for (i = 0; i < clpv_lpv_parts[k].n; i++) out[off++] = m->p[k].x[i];
    out[24] = m->has_rho ? m->rho_d : NAN;
    out[25] = m->has_rho ? m->rho_2 : NAN;
    for (k = 0; k < 2; k++) {
        const part *p = &m->p[k];
        out[26 + k] = p->has_zoh ? p->zoh_h : p->has_acted ? p->acted_h : NAN;
    }
    for (k = 0; k < 12; k++) out[28 + k] = m->xi[k];
    for (k = 0; k < 6; k++) out[40 + k] = m->has_last ? m->last_u[k] : NAN;
    out[46] = m->has_last ? m->last_h : NAN;
    out[47] = m->outside ? 1.0 : 0.0;
}

int clpv_model_set_internal(clpv_ctx *ctx, clpv_model *m, const clpv_values *v, const double *s,
                            size_t len, int after_init, char *err, size_t n) {
    char a[CLPV_NUM], b[CLPV_NUM];
    int k, all_nan = 1, all_finite = 1, with_rho;
    (void)ctx;
    if (len != INTERNAL_LEN) {
        snprintf(err, n,
                 "controller state has 48 values (24 states, 23 of schedule memory, 1 flag), got %lu",
                 (unsigned long)len);
        return CLPV_ERROR;
    }
    for (k = 0; k < 24; k++) {
        if (!isfinite(s[k])) {
            snprintf(err, n, "controller state value %s is not finite", clpv_fmt(a, s[k]));
            return CLPV_ERROR;
        }
    }
    with_rho = isfinite(s[24]) && isfinite(s[25]);
    if (!with_rho && !(isnan(s[24]) && isnan(s[25]))) {
        snprintf(err, n, "scheduled rho (%s, %s) must be finite or both NaN", clpv_fmt(a, s[24]),
                 clpv_fmt(b, s[25]));
        return CLPV_ERROR;
    }
    if (with_rho) {
        char kin[400];
        if (kin_check(s[24], CLPV_LPV_ROTATING ? 0.0 : s[25], kin, sizeof kin) != CLPV_OK) {
            snprintf(err, n, "K(rho) cannot be evaluated: %s", kin);
            return CLPV_ERROR;
        }
    }
    for (k = 28; k < 40; k++) {
        if (!isfinite(s[k])) {
            snprintf(err, n, "anti-windup deviation value %s is not finite", clpv_fmt(a, s[k]));
            return CLPV_ERROR;
        }
    }
    for (k = 40; k < 47; k++) {
        if (!isnan(s[k])) all_nan = 0;
        if (!isfinite(s[k])) all_finite = 0;
    }
    if (!all_nan && !(all_finite && s[46] > 0.0)) {
        snprintf(err, n,
                 "the last command in the controller memory must be finite with a positive step, or all NaN");
        return CLPV_ERROR;
    }
    set_state(m, s);
    if (with_rho && lpv_schedule(m, s[24], s[25], err, n) != CLPV_OK) return CLPV_ERROR;
    for (k = 0; k < 2; k++) {
        double h = s[26 + k];
        m->p[k].has_zoh = 0;
        m->p[k].has_acted = isfinite(h) && h > 0.0;
        m->p[k].acted_h = h;
    }
    for (k = 0; k < 12; k++) m->xi[k] = s[28 + k];
    m->has_last = !all_nan;
    if (m->has_last) {
        for (k = 0; k < 6; k++) m->last_u[k] = s[40 + k];
        m->last_h = s[46];
    }
    /* the configuration is not part of the internal state: it follows from the parameters
     * restored with the values (as the Rust model's restored(), for a state saved after
     * initialisation) */
    if (after_init && configure(v, m, err, n) != CLPV_OK) return CLPV_ERROR;
    m->meas_valid = 0;
    m->outside = s[47] != 0.0;
    return CLPV_OK;
}
