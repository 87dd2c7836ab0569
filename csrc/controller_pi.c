/* The cluster-space PI controller (ClusterLpv_PI) in C99: the numerics of src/lpv/pi.rs,
 * src/lpv/law.rs (PiControlLaw, the measurement and the schedule), src/lpv/limited.rs (the
 * limits, the allocation, the back-calculation), src/lpv/saturation.rs and
 * src/models/controller/model.rs (the FMU policy: strict scheduling, out_of_design, warnings),
 * the same algorithms in the same order of operations (compile with -ffp-contract=off).
 *
 *   v_cluster = Kp e + Ki q,  q' = e,  v_cmd = J^-1 v_cluster        (section III of the paper)
 *
 * with J^-1 (eq. 8 inverted) at the measured pose, d floored to PI_D_MIN. The gains, the box,
 * the value references, start values and ranges are generated from the Rust artifact and
 * variable table (clpv_model.h, clpv_model.c). The LPV laws have no C numerics yet: the
 * exporter refuses --c-sources for them. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "clpv.h"

#define PI 3.14159265358979323846

/* anti_windup codes (src/lpv/antiwindup.rs Compensation) */
enum { AW_NONE = 0, AW_BACK = 1 };
/* allocation codes (src/lpv/saturation.rs Allocation) */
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

typedef struct {
    double lo[6], hi[6];
} feasible;

typedef struct {
    double u[6], alpha_shape, alpha_pose;
} allocated;

/* the limited PI law (LimitedLaw around PiControlLaw) */
typedef struct {
    double q[6];
    double lim[4]; /* v_translation, v_rotation, a_translation, a_rotation (0: none) */
    int allocation, compensation;
    int has_last;
    double last_u[6], last_h;
    /* the anti-windup deviation of a designed compensator: the PI has none, so it is only
     * kept for the FMU state (zero unless an FMU state set it) */
    double xi[12];
} law;

struct clpv_model {
    law l;
    measurement meas;
    int meas_valid;
    int outside;
};

const size_t clpv_model_size = sizeof(struct clpv_model);

static const unsigned VR_CREF[6] = {CLPV_VR_c_ref_xc, CLPV_VR_c_ref_yc, CLPV_VR_c_ref_theta_c,
                                    CLPV_VR_c_ref_d,  CLPV_VR_c_ref_phi1, CLPV_VR_c_ref_phi2};
static const unsigned VR_C[6] = {CLPV_VR_c_xc, CLPV_VR_c_yc,   CLPV_VR_c_theta_c,
                                 CLPV_VR_c_d,  CLPV_VR_c_phi1, CLPV_VR_c_phi2};
static const unsigned VR_X0[6] = {CLPV_VR_x0_1_, CLPV_VR_x0_2_, CLPV_VR_x0_3_,
                                  CLPV_VR_x0_4_, CLPV_VR_x0_5_, CLPV_VR_x0_6_};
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

/* Jacobian::at: d checked against the kinematic limit; CLPV_ERROR with the reason */
static int jac_at(double d, double thc, jac *j, char *err, size_t n) {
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

/* J^-1 x as nalgebra's Matrix6 * Vector6 sums it: column by column, every entry (zeros too) */
static void jac_inverse_apply(const jac *j, const double x[6], double out[6]) {
    double s = j->s, c = j->c, d = j->d;
    const double m[6][6] = {
        {1.0, 0.0, -d * s, c, 0.0, 0.0},  {0.0, 1.0, d * c, s, 0.0, 0.0},
        {0.0, 0.0, 1.0, 0.0, 1.0, 0.0},   {1.0, 0.0, d * s, -c, 0.0, 0.0},
        {0.0, 1.0, -d * c, -s, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0, 0.0, 1.0},
    };
    int r, k;
    for (r = 0; r < 6; r++) {
        double y = m[r][0] * x[0];
        for (k = 1; k < 6; k++) y = m[r][k] * x[k] + y;
        out[r] = y;
    }
}

/* ------------------------------------------------------------------------------------------
 * the schedule on the PI's box (src/lpv/law.rs schedule): d >= PI_D_MIN, any heading */

static double clamp(double x, double lo, double hi) {
    if (x < lo) return lo;
    if (x > hi) return hi;
    return x;
}

static schedule schedule_of(double d, double theta_c, double tol) {
    schedule s;
    double dd, side, t, t_out = 0.0, t_side;
    double lo = CLPV_BOX_RHO2_MIN, hi = CLPV_BOX_RHO2_MAX;
    int d_out;
#if CLPV_BOX_D_MAX_OPEN
    dd = d < CLPV_BOX_D_MIN ? CLPV_BOX_D_MIN : d;
    side = CLPV_BOX_D_MIN;
#else
    dd = clamp(d, CLPV_BOX_D_MIN, CLPV_BOX_D_MAX);
    side = CLPV_BOX_D_MAX - CLPV_BOX_D_MIN;
#endif
    d_out = fabs(dd - d) > tol * side;
    /* clamp_heading */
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

/* ------------------------------------------------------------------------------------------
 * the PI law (src/lpv/pi.rs, src/lpv/law.rs PiControlLaw) */

/* v_cmd = J^-1 (Kp e + Ki q) */
static void pi_command(const law *l, const measurement *m, double out[6]) {
    double vc[6];
    int k;
    for (k = 0; k < 6; k++) vc[k] = clpv_pi_kp[k] * m->e[k] + clpv_pi_ki[k] * l->q[k];
    jac_inverse_apply(&m->j, vc, out);
}

/* the integral time K_p / K_i of the slowest channel, at least 1e-3 s */
static double tracking_time(void) {
    double t = 0.0;
    int k;
    for (k = 0; k < 6; k++)
        if (clpv_pi_ki[k] > 0.0) t = fmax(t, clpv_pi_kp[k] / clpv_pi_ki[k]);
    return fmax(t, 1e-3);
}

/* ------------------------------------------------------------------------------------------
 * limits and allocation (src/lpv/saturation.rs) */

static int limits_none(const law *l) {
    return l->lim[0] == 0.0 && l->lim[1] == 0.0 && l->lim[2] == 0.0 && l->lim[3] == 0.0;
}

static int limits_acceleration(const law *l) { return l->lim[2] > 0.0 || l->lim[3] > 0.0; }

static double limit_of(double x) { return x > 0.0 ? x : HUGE_VAL; }

static feasible feasible_of(const law *l, const double *last, double h) {
    feasible f;
    int k;
    for (k = 0; k < 6; k++) {
        int rot = k % 3 == 2;
        double v = limit_of(rot ? l->lim[1] : l->lim[0]);
        double lo = -v, hi = v;
        if (last != NULL) {
            double a = limit_of(rot ? l->lim[3] : l->lim[2]) * h;
            if (isfinite(a)) {
                lo = fmax(lo, last[k] - a);
                hi = fmin(hi, last[k] + a);
            }
        }
        f.lo[k] = lo;
        f.hi[k] = hi;
    }
    return f;
}

static int f_contains(const feasible *f, const double u[6]) {
    int k;
    for (k = 0; k < 6; k++)
        if (!(u[k] >= f->lo[k] && u[k] <= f->hi[k])) return 0;
    return 1;
}

static void f_clamp(const feasible *f, const double u[6], double out[6]) {
    int k;
    for (k = 0; k < 6; k++) out[k] = clamp(u[k], f->lo[k], f->hi[k]);
}

/* the largest alpha in [0, 1] with b + alpha dv in the box */
static double f_max_fraction(const feasible *f, const double b[6], const double dv[6]) {
    double alpha = 1.0;
    int k;
    for (k = 0; k < 6; k++) {
        if (dv[k] > 0.0) alpha = fmin(alpha, (f->hi[k] - b[k]) / dv[k]);
        else if (dv[k] < 0.0) alpha = fmin(alpha, (f->lo[k] - b[k]) / dv[k]);
    }
    return fmax(alpha, 0.0);
}

static void add_scaled(const double b[6], double alpha, const double dv[6], double out[6]) {
    int k;
    for (k = 0; k < 6; k++) out[k] = b[k] + alpha * dv[k];
}

/* allocate(): the separation part, then the headings, then the pose, each scaled in the room
 * left (priority), or the whole change by one factor (directional) */
static allocated allocate(const double ud[6], const jac *j, const feasible *f, const double b[6],
                          int mode) {
    allocated a;
    double delta[6], tmp[6];
    int k;
    if (f_contains(f, ud)) {
        memcpy(a.u, ud, sizeof a.u);
        a.alpha_shape = a.alpha_pose = 1.0;
        return a;
    }
    for (k = 0; k < 6; k++) delta[k] = ud[k] - b[k];
    if (mode == ALLOC_DIRECTIONAL) {
        double al = f_max_fraction(f, b, delta);
        add_scaled(b, al, delta, tmp);
        f_clamp(f, tmp, a.u);
        a.alpha_shape = a.alpha_pose = al;
    } else {
        double c[6], v[6], dd[6], dphi[6], dp[6], b1[6], b2[6], a_d, a_phi, a_p;
        jac_apply(j, delta, c);
        for (k = 0; k < 6; k++) v[k] = 0.0;
        v[3] = c[3];
        jac_inverse_apply(j, v, dd);
        v[3] = 0.0;
        v[4] = c[4];
        v[5] = c[5];
        jac_inverse_apply(j, v, dphi);
        v[0] = c[0];
        v[1] = c[1];
        v[2] = c[2];
        v[4] = v[5] = 0.0;
        jac_inverse_apply(j, v, dp);
        a_d = f_max_fraction(f, b, dd);
        add_scaled(b, a_d, dd, tmp);
        f_clamp(f, tmp, b1);
        a_phi = f_max_fraction(f, b1, dphi);
        add_scaled(b1, a_phi, dphi, tmp);
        f_clamp(f, tmp, b2);
        a_p = f_max_fraction(f, b2, dp);
        add_scaled(b2, a_p, dp, tmp);
        f_clamp(f, tmp, a.u);
        a.alpha_shape = fmin(a_d, a_phi);
        a.alpha_pose = a_p;
    }
    return a;
}

/* LimitedLaw::allocated: the law's command made to fit the speed box, then moved from the
 * last applied command as far as the acceleration limits allow */
static allocated law_allocated(const law *l, const measurement *m) {
    allocated a;
    double ud[6], zero[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    feasible speed;
    pi_command(l, m, ud);
    if (limits_none(l)) {
        memcpy(a.u, ud, sizeof a.u);
        a.alpha_shape = a.alpha_pose = 1.0;
        return a;
    }
    speed = feasible_of(l, NULL, 0.0);
    a = allocate(ud, &m->plant_j, &speed, zero, l->allocation);
    if (!limits_acceleration(l)) return a;
    if (!l->has_last) {
        memcpy(a.u, zero, sizeof a.u);
        a.alpha_shape = a.alpha_pose = 0.0;
        return a;
    } else {
        feasible rate = feasible_of(l, l->last_u, l->last_h);
        double delta[6], u[6], beta;
        int k;
        for (k = 0; k < 6; k++) delta[k] = a.u[k] - l->last_u[k];
        beta = f_max_fraction(&rate, l->last_u, delta);
        for (k = 0; k < 6; k++) u[k] = l->last_u[k] + beta * delta[k];
        f_clamp(&rate, u, a.u);
        a.alpha_shape *= beta;
        a.alpha_pose *= beta;
        return a;
    }
}

/* LimitedLaw::step: the integrator over h with e held, then the back-calculation
 * q += (h / T_t) J du / K_i when the command was made to fit (src/lpv/antiwindup.rs).
 * On CLPV_ERROR the law is unchanged. */
static int law_step(law *l, const measurement *m, double h, char *err, size_t n) {
    law next = *l;
    char buf[CLPV_NUM];
    int k;
    double u[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, uc[6], du[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    if (!limits_none(l)) {
        allocated a = law_allocated(l, m);
        memcpy(u, a.u, sizeof u);
        pi_command(l, m, uc);
        for (k = 0; k < 6; k++) du[k] = u[k] - uc[k];
    }
    for (k = 0; k < 6; k++) next.q[k] += h * m->e[k];
    for (k = 0; k < 6; k++) {
        if (!isfinite(next.q[k])) {
            snprintf(err, n, "the integrator state %s left the finite range", clpv_fmt(buf, next.q[k]));
            return CLPV_ERROR;
        }
    }
    if (!limits_none(l)) {
        if (l->compensation == AW_BACK) {
            double gain = fmin(h / tracking_time(), 1.0), dc[6];
            jac_apply(&m->j, du, dc);
            for (k = 0; k < 6; k++)
                if (clpv_pi_ki[k] != 0.0) next.q[k] += gain * dc[k] / clpv_pi_ki[k];
        }
        next.has_last = 1;
        memcpy(next.last_u, u, sizeof u);
        next.last_h = h;
    }
    *l = next;
    return CLPV_OK;
}

/* ------------------------------------------------------------------------------------------
 * the FMU policy (src/models/controller/model.rs) */

static int read_inputs(const clpv_values *v, double r[6], double c[6], char *err, size_t n) {
    char buf[CLPV_NUM];
    int k;
    for (k = 0; k < 6; k++) {
        r[k] = v->real[VR_CREF[k]];
        c[k] = v->real[VR_C[k]];
        if (!isfinite(r[k])) {
            snprintf(err, n, "input c_ref.%s = %s is not finite", CL_NAMES[k], clpv_fmt(buf, r[k]));
            return CLPV_ERROR;
        }
        if (!isfinite(c[k])) {
            snprintf(err, n, "input c.%s = %s is not finite", CL_NAMES[k], clpv_fmt(buf, c[k]));
            return CLPV_ERROR;
        }
    }
    return CLPV_OK;
}

/* PiControlLaw::measure: the schedule, the wrapped error and the Jacobian */
static int measure(const clpv_values *v, measurement *m, char *err, size_t n) {
    double r[6], c[6];
    int k;
    if (read_inputs(v, r, c, err, n) != CLPV_OK) return CLPV_ERROR;
    m->sch = schedule_of(c[3], c[2], v->real[CLPV_VR_box_tolerance]);
    for (k = 0; k < 6; k++) {
        m->e[k] = r[k] - c[k];
        if (clpv_cluster_is_angle[k]) m->e[k] = wrap_angle(m->e[k]);
    }
    if (jac_at(m->sch.d, m->sch.rho2, &m->j, err, n) != CLPV_OK) return CLPV_ERROR;
    m->plant_j = m->j;
    return CLPV_OK;
}

static int write_outputs(const law *l, const measurement *m, clpv_values *v, char *err, size_t n) {
    allocated a = law_allocated(l, m);
    double vcl[6];
    int k;
    jac_apply(&m->j, a.u, vcl);
    for (k = 0; k < 6; k++) {
        if (!(isfinite(a.u[k]) && isfinite(vcl[k]))) {
            snprintf(err, n, "the controller output is not finite");
            return CLPV_ERROR;
        }
    }
    for (k = 0; k < 6; k++) {
        v->real[VR_UCMD[k]] = a.u[k];
        v->real[VR_UCL[k]] = vcl[k];
        v->real[VR_E[k]] = m->e[k];
    }
    v->real[CLPV_VR_rho_d] = m->sch.d;
    v->real[CLPV_VR_rho_theta_c] = m->sch.rho2;
    v->real[CLPV_VR_command_scale_shape] = a.alpha_shape;
    v->real[CLPV_VR_command_scale_pose] = a.alpha_pose;
    v->boolean[CLPV_VR_out_of_design] = m->sch.outside;
    return CLPV_OK;
}

/* measures the inputs and writes every output; on CLPV_ERROR the values are as they were */
static int evaluate(clpv_model *mo, clpv_values *v, char *err, size_t n) {
    measurement m;
    clpv_values out;
    mo->meas_valid = 0;
    if (measure(v, &m, err, n) != CLPV_OK) return CLPV_ERROR;
    out = *v;
    if (write_outputs(&mo->l, &m, &out, err, n) != CLPV_OK) return CLPV_ERROR;
    *v = out;
    mo->meas = m;
    mo->meas_valid = 1;
    return CLPV_OK;
}

static void outside_message(const schedule *s, char *buf, size_t n) {
    char a[CLPV_NUM], b[CLPV_NUM];
    /* no directive inside the call: snprintf may be a macro (macOS) */
#if CLPV_BOX_D_MAX_OPEN
    const char *d_max = "inf";
    (void)b;
#else
    const char *d_max = clpv_fmt(b, CLPV_BOX_D_MAX);
#endif
    snprintf(buf, n,
             "measured rho = (d = %.6f m, %s = %.6f %s) is outside the box the design's guarantee covers (d in [%s, %s] m, %s in [%.4f, %.4f] %s)",
             s->measured_d, CLPV_SECOND_NAME, s->measured_rho2, CLPV_SECOND_UNIT,
             clpv_fmt(a, CLPV_BOX_D_MIN), d_max, CLPV_SECOND_NAME, CLPV_BOX_RHO2_MIN,
             CLPV_BOX_RHO2_MAX, CLPV_SECOND_UNIT);
}

/* the limits, the allocation and the compensation from the parameters (LimitedLaw::configure
 * after Limits::validated, Allocation::from_code, Compensation::from_code); CLPV_ERROR with the
 * reason, l unchanged */
static int configure(const clpv_values *v, law *l, char *err, size_t n) {
    char a[CLPV_NUM];
    double lim[4];
    int k, code, allocation;
    for (k = 0; k < 4; k++) {
        double x = v->real[VR_LIM[k]];
        if (!(isfinite(x) && x >= 0.0)) {
            snprintf(err, n, "parameter %s = %s must be finite and >= 0 (0: no limit)", LIM_NAMES[k],
                     clpv_fmt(a, x));
            return CLPV_ERROR;
        }
        lim[k] = x;
    }
    code = v->integer[CLPV_VR_allocation];
    if (code != ALLOC_PRIORITY && code != ALLOC_DIRECTIONAL) {
        snprintf(err, n,
                 "parameter allocation = %d must be 1 (shape before pose) or 2 (directional, one factor)",
                 code);
        return CLPV_ERROR;
    }
    allocation = code;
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
    memcpy(l->lim, lim, sizeof lim);
    l->allocation = allocation;
    l->compensation = code;
    return CLPV_OK;
}

/* ------------------------------------------------------------------------------------------
 * the model interface (clpv.h) */

void clpv_model_fresh(clpv_model *m) { memset(m, 0, sizeof *m); }

void clpv_model_release(clpv_ctx *ctx, clpv_model *m) {
    (void)ctx;
    (void)m;
}

int clpv_model_copy(clpv_ctx *ctx, clpv_model *dst, const clpv_model *src) {
    (void)ctx;
    *dst = *src;
    return CLPV_OK;
}

void clpv_model_inputs_changed(clpv_model *m) { m->meas_valid = 0; }

int clpv_model_initialize(clpv_ctx *ctx, clpv_model *m, clpv_values *v, char *err, size_t n) {
    clpv_model next = *m;
    clpv_values vals = *v;
    char a[CLPV_NUM], msg[1024], w[1400];
    double bt;
    int k, code;
    for (k = 0; k < 6; k++) next.l.q[k] = v->real[VR_X0[k]];
    for (k = 0; k < 6; k++) {
        if (!isfinite(next.l.q[k])) {
            snprintf(err, n, "parameters x0: %s is not finite", clpv_fmt(a, next.l.q[k]));
            return CLPV_ERROR;
        }
    }
    next.l.has_last = 0;
    for (k = 0; k < 12; k++) next.l.xi[k] = 0.0;
    bt = v->real[CLPV_VR_box_tolerance];
    if (!(bt >= CLPV_MIN_box_tolerance && bt <= CLPV_MAX_box_tolerance)) {
        char lo[CLPV_NUM], hi[CLPV_NUM];
        snprintf(err, n, "parameter box_tolerance = %s must be in [%s, %s]", clpv_fmt(a, bt),
                 clpv_fmt(lo, CLPV_MIN_box_tolerance), clpv_fmt(hi, CLPV_MAX_box_tolerance));
        return CLPV_ERROR;
    }
    if (configure(v, &next.l, err, n) != CLPV_OK) return CLPV_ERROR;
    code = v->integer[CLPV_VR_out_of_design_status];
    if (code < 0 || code > 2) {
        snprintf(err, n,
                 "parameter out_of_design_status = %d must be 0 (OK), 1 (Warning) or 2 (Discard)", code);
        return CLPV_ERROR;
    }
    next.outside = 0;
    if (evaluate(&next, &vals, err, n) != CLPV_OK) return CLPV_ERROR;
    if (next.meas.sch.outside) {
        char b[CLPV_NUM], c[CLPV_NUM];
        outside_message(&next.meas.sch, msg, sizeof msg);
        if (vals.boolean[CLPV_VR_strict_scheduling]) {
            snprintf(err, n, "%s (strict_scheduling)", msg);
            return CLPV_ERROR;
        }
        snprintf(w, sizeof w, "at initialisation: %s; clamped to (d = %s, %s = %s)", msg,
                 clpv_fmt(b, next.meas.sch.d), CLPV_SECOND_NAME, clpv_fmt(c, next.meas.sch.rho2));
        clpv_warn(ctx, w);
        next.outside = 1;
    }
    *m = next;
    *v = vals;
    return CLPV_OK;
}

int clpv_model_update_outputs(clpv_ctx *ctx, clpv_model *m, clpv_values *v, char *err, size_t n) {
    (void)ctx;
    return evaluate(m, v, err, n);
}

int clpv_model_prepare_step(clpv_ctx *ctx, clpv_model *m, clpv_values *v, char *err, size_t n) {
    (void)ctx;
    m->meas_valid = 0;
    if (measure(v, &m->meas, err, n) != CLPV_OK) return CLPV_ERROR;
    m->meas_valid = 1;
    return CLPV_OK;
}

int clpv_model_do_step(clpv_ctx *ctx, clpv_model *m, clpv_values *v, double t, double h,
                       char *err, size_t n) {
    measurement me;
    law before;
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
    before = m->l;
    if (law_step(&m->l, &me, h, err, n) != CLPV_OK) return CLPV_ERROR;
    /* the outputs at t + h with the inputs of the step: only the state moved */
    if (write_outputs(&m->l, &me, v, err, n) != CLPV_OK) {
        char ignored[8];
        m->l = before;
        (void)write_outputs(&m->l, &me, v, ignored, sizeof ignored);
        return CLPV_ERROR;
    }
    m->outside = me.sch.outside;
    return status;
}

/* [q (6), anti-windup deviation (12), last command (6) and its step (NaN: none), outside
 * flag]: the Rust internal_state() of ControllerModel (law state, LimitedLaw memory, flag) */
#define INTERNAL_LEN 26

size_t clpv_model_internal_len(const clpv_model *m) {
    (void)m;
    return INTERNAL_LEN;
}

void clpv_model_internal(const clpv_model *m, double *out) {
    int k;
    for (k = 0; k < 6; k++) out[k] = m->l.q[k];
    for (k = 0; k < 12; k++) out[6 + k] = m->l.xi[k];
    for (k = 0; k < 6; k++) out[18 + k] = m->l.has_last ? m->l.last_u[k] : NAN;
    out[24] = m->l.has_last ? m->l.last_h : NAN;
    out[25] = m->outside ? 1.0 : 0.0;
}

int clpv_model_set_internal(clpv_ctx *ctx, clpv_model *m, const clpv_values *v, const double *s,
                            size_t len, int after_init, char *err, size_t n) {
    char a[CLPV_NUM];
    int k, all_nan = 1, all_finite = 1;
    law l = m->l;
    (void)ctx;
    if (len != INTERNAL_LEN) {
        snprintf(err, n,
                 "controller state has 26 values (6 states, 19 of schedule memory, 1 flag), got %lu",
                 (unsigned long)len);
        return CLPV_ERROR;
    }
    for (k = 0; k < 6; k++) {
        if (!isfinite(s[k])) {
            snprintf(err, n, "%s is not finite", clpv_fmt(a, s[k]));
            return CLPV_ERROR;
        }
        l.q[k] = s[k];
    }
    for (k = 6; k < 18; k++) {
        if (!isfinite(s[k])) {
            snprintf(err, n, "anti-windup deviation value %s is not finite", clpv_fmt(a, s[k]));
            return CLPV_ERROR;
        }
        l.xi[k - 6] = s[k];
    }
    for (k = 18; k < 25; k++) {
        if (!isnan(s[k])) all_nan = 0;
        if (!isfinite(s[k])) all_finite = 0;
    }
    if (all_nan) {
        l.has_last = 0;
    } else if (all_finite && s[24] > 0.0) {
        l.has_last = 1;
        for (k = 0; k < 6; k++) l.last_u[k] = s[18 + k];
        l.last_h = s[24];
    } else {
        snprintf(err, n,
                 "the last command in the controller memory must be finite with a positive step, or all NaN");
        return CLPV_ERROR;
    }
    /* the configuration is not part of the internal state: it follows from the parameters
     * restored with the values (as the Rust model's restored(), for a state saved after
     * initialisation), and the last command must fit its speed limits (the next step's box
     * would be empty otherwise) */
    if (after_init && configure(v, &l, err, n) != CLPV_OK) return CLPV_ERROR;
    if (after_init && l.has_last) {
        feasible speed = feasible_of(&l, NULL, 0.0);
        for (k = 0; k < 6; k++) {
            if (!(l.last_u[k] >= speed.lo[k] && l.last_u[k] <= speed.hi[k])) {
                char b[CLPV_NUM];
                snprintf(err, n,
                         "the last command in the controller memory, channel %d = %s, is outside the speed limit %s of this instance",
                         k + 1, clpv_fmt(a, l.last_u[k]), clpv_fmt(b, speed.hi[k]));
                return CLPV_ERROR;
            }
        }
    }
    m->l = l;
    m->meas_valid = 0;
    m->outside = s[25] != 0.0;
    return CLPV_OK;
}
