//! The C99 sources of a controller FMU (issue 24): the hand-written numerics of its law and
//! the artifact's numbers and the Rust law's constants generated into `clpv_model.h` and
//! `clpv_model.c` next to the variable table (`generated_sources_with`).
//!
//! The cluster-space PI (`csrc/controller_pi.c`) and the LPV controllers
//! (`csrc/controller_lpv.c`, with the blocks of `K(rho)` of [`crate::lpv::affine`] generated
//! as tables) have C numerics; an artifact with a designed anti-windup compensator (the
//! `*_limited` presets) is refused with the reason, so that no FMU carries sources that compute
//! something else than its Rust runtime. The paper-window LPV controllers share
//! `controller_lpv.c` (world frame: scheduled on the measured heading).

use super::{c_double, c_literal, generated_sources_with, RUNTIME_FILES};
use crate::cluster::{CLUSTER_IS_ANGLE, D_MIN};
use crate::lpv::artifact::{ControllerData, LpvData};
use crate::lpv::law::{limited_law_for, ControlLaw, PI_D_MIN};
use crate::models::controller::ControllerSpec;
use nalgebra::DMatrix;
use std::fmt::Write;

/// The hand-written numerics of the PI controller.
pub const PI_FILE: (&str, &str) = (
    "controller_pi.c",
    include_str!("../../../csrc/controller_pi.c"),
);

/// Whether the world-frame (paper-window) LPV designs are exported with C sources
/// (`csrc/controller_lpv.c` with `CLPV_LPV_ROTATING 0`; their agreement with the Rust runtime is
/// shown on the paper scenario, `python_harness/tests/test_c_lpv_controller_agrees.py`).
const WORLD_FRAME_IN_C: bool = true;

/// The hand-written numerics of the LPV controllers.
pub const LPV_FILE: (&str, &str) = (
    "controller_lpv.c",
    include_str!("../../../csrc/controller_lpv.c"),
);

/// Every C source of the controller's FMU, generated and hand-written, in a fixed order; `Err`
/// naming the controller and the reason when its law has no C numerics (an LPV artifact with a
/// designed anti-windup compensator).
pub fn controller_sources(spec: &ControllerSpec) -> Result<Vec<(String, String)>, String> {
    let id = &spec.info.model_identifier;
    if let ControllerData::Pi3(_) = &spec.artifact.controller {
        return Err(format!("controller {id}: the three-rover PI has no C numerics (csrc/ holds the two-rover controllers' only), so no C sources or C-built binaries can be exported for it; export it without --c-sources/--c-platform"));
    }
    let law = limited_law_for(&spec.artifact)?;
    let b = law.scheduling_box();
    let (name, unit) = law.second_scheduling_value();
    let mut h = String::from("\n/* the controller's law (src/lpv/law.rs, src/cluster/) */\n");
    let _ = writeln!(h, "#define CLPV_D_MIN {}", c_double(D_MIN)?);
    let _ = writeln!(h, "#define CLPV_BOX_D_MIN {}", c_double(b.d_min)?);
    if b.d_max.is_finite() {
        let _ = writeln!(h, "#define CLPV_BOX_D_MAX_OPEN 0");
        let _ = writeln!(h, "#define CLPV_BOX_D_MAX {}", c_double(b.d_max)?);
    } else {
        let _ = writeln!(h, "#define CLPV_BOX_D_MAX_OPEN 1");
    }
    let _ = writeln!(h, "#define CLPV_BOX_RHO2_MIN {}", c_double(b.rho2_min)?);
    let _ = writeln!(h, "#define CLPV_BOX_RHO2_MAX {}", c_double(b.rho2_max)?);
    let _ = writeln!(h, "#define CLPV_SECOND_NAME {}", c_literal(name));
    let _ = writeln!(h, "#define CLPV_SECOND_UNIT {}", c_literal(unit));
    let _ = writeln!(
        h,
        "#define CLPV_DESIGNED_AW {}",
        u8::from(law.has_designed_compensator())
    );
    h.push_str("extern CLPV_INTERNAL const unsigned char clpv_cluster_is_angle[6];\n");
    let angles: Vec<&str> = CLUSTER_IS_ANGLE
        .iter()
        .map(|&a| if a { "1" } else { "0" })
        .collect();
    let mut c = format!(
        "\nconst unsigned char clpv_cluster_is_angle[6] = {{{}}};\n",
        angles.join(", ")
    );
    let numerics = match &spec.artifact.controller {
        ControllerData::Pi(pi) => {
            h.push_str("extern CLPV_INTERNAL const double clpv_pi_kp[6];\n");
            h.push_str("extern CLPV_INTERNAL const double clpv_pi_ki[6];\n");
            c.push_str("\n/* the artifact's gains (cluster order) */\n");
            let _ = writeln!(c, "const double clpv_pi_kp[6] = {{{}}};", list(&pi.kp)?);
            let _ = writeln!(c, "const double clpv_pi_ki[6] = {{{}}};", list(&pi.ki)?);
            PI_FILE
        }
        ControllerData::Lpv(l) => {
            if l.anti_windup.is_some() {
                return Err(format!(
                    "controller {id}: its artifact carries a designed anti-windup compensator (anti_windup in the artifact, the *_limited presets), which has no C numerics yet (csrc/controller_lpv.c runs the LPV law without the rovers' limits), so no C sources or C-built binaries can be exported for it; export it without --c-sources/--c-platform"
                ));
            }
            if !WORLD_FRAME_IN_C && l.model.frame != crate::lpv::augmented::Frame::Rotating {
                return Err(format!(
                    "controller {id}: its paper-window (world-frame) LPV law has no C numerics checked against the Rust runtime yet (csrc/controller_lpv.c is checked for the any-heading, rotating-frame designs), so no C sources or C-built binaries can be exported for it; export it without --c-sources/--c-platform"
                ));
            }
            let (lh, lc) = lpv_tables(id, l)?;
            h.push_str(&lh);
            c.push_str(&lc);
            LPV_FILE
        }
        ControllerData::Pi3(_) => unreachable!("refused above"),
    };
    let mut out: Vec<(String, String)> = RUNTIME_FILES
        .iter()
        .map(|(n, t)| (n.to_string(), t.to_string()))
        .collect();
    out.push((numerics.0.to_string(), numerics.1.to_string()));
    out.extend(generated_sources_with(&spec.info, &h, &c)?);
    Ok(out)
}

fn list(x: &[f64]) -> Result<String, String> {
    Ok(x.iter()
        .map(|&v| c_double(v))
        .collect::<Result<Vec<_>, _>>()?
        .join(", "))
}

/// `static const double` of a column-major matrix (its storage order, as the Rust code
/// reads it).
fn matrix(c: &mut String, name: &str, m: &DMatrix<f64>) -> Result<(), String> {
    let _ = writeln!(
        c,
        "static const double {name}[{}] = {{{}}};",
        m.len().max(1),
        list(m.as_slice())?
    );
    Ok(())
}

/// The blocks of `K(rho)` of each subsystem ([`crate::lpv::affine`]), the robot transform,
/// the weights and the frame, as the C numerics (`csrc/controller_lpv.c`) read them.
fn lpv_tables(id: &str, l: &LpvData) -> Result<(String, String), String> {
    use crate::lpv::augmented::{Frame, Subsystem};
    let ctrl = l.controller()?;
    let h = lpv_header(l.model.frame == Frame::Rotating)?;
    let mut c = String::from(
        "\n/* the LPV law: the blocks of each subsystem's K(rho) (src/lpv/affine.rs) */\n",
    );
    lpv_shared_tables(&mut c, l)?;
    let subs: Vec<Subsystem> = ctrl.subsystems().collect();
    let blocks = ctrl.affine_blocks();
    if subs != [Subsystem::Centre, Subsystem::Shape] || blocks.len() != 2 {
        return Err(format!(
            "controller {id}: the C numerics need the centre and shape subsystems, in that order, got {subs:?}"
        ));
    }
    let mut parts = Vec::new();
    for (k, (sub, a)) in subs.iter().zip(blocks).enumerate() {
        check_fixed(id, *sub, a, l)?;
        parts.push(part_tables(&mut c, k, *sub, a)?);
    }
    let _ = writeln!(
        c,
        "\nconst clpv_lpv_part clpv_lpv_parts[2] = {{\n{}\n}};",
        parts.join(",\n")
    );
    Ok((h, c))
}

/// The LPV law's part of `clpv_model.h`: the frame, the PI floor on `d`, the scheduled values'
/// indices and the type of one subsystem's tables.
fn lpv_header(rotating: bool) -> Result<String, String> {
    use crate::lpv::augmented::{value, N_VALUES};
    let mut h = String::from("\n/* the LPV law (src/lpv/sampled.rs, affine.rs, augmented.rs) */\n");
    let _ = writeln!(h, "#define CLPV_LPV_ROTATING {}", u8::from(rotating));
    let _ = writeln!(h, "#define CLPV_PI_D_MIN {}", c_double(PI_D_MIN)?);
    let _ = writeln!(h, "#define CLPV_N_VALUES {N_VALUES}");
    let _ = writeln!(h, "#define CLPV_VALUE_W1 {}", value::W1);
    let _ = writeln!(h, "#define CLPV_VALUE_W2 {}", value::W2);
    let _ = writeln!(h, "#define CLPV_VALUE_OMEGA {}", value::OMEGA);
    h.push_str(
        "/* one decoupled subsystem's K(rho) = its blocks around the reference values v0 */
typedef struct {
    const char *name;
    unsigned m, n;          /* channels, states (4 m) */
    const unsigned *rows;   /* its cluster channels (rows of J, the error's channels) */
    const unsigned *cols;   /* its transformed robot channels (columns of J T_v') */
    const double *v0;       /* CLPV_N_VALUES reference values */
    unsigned n_fixed;       /* values outside the blocks (they must not move) */
    const unsigned *fixed;
    const double *ak0, *ck0, *bk; /* column-major n x n, m x n, n x m */
    const double *tv;       /* T_v' on its output channels, two zero rows below: 8 x m */
    unsigned n_a;           /* (k, P_k): the values in A */
    const unsigned *a_k;
    const double *a_p;
    unsigned n_c;           /* (l, L_l, G_l): the values in C1 */
    const unsigned *c_l;
    const double *c_ll, *c_gl;
    unsigned n_q;           /* (l, l', Q_ll') */
    const unsigned *q_l, *q_l2;
    const double *q;
} clpv_lpv_part;
extern CLPV_INTERNAL const clpv_lpv_part clpv_lpv_parts[2];
/* T_v' row-major (T_v: src/lpv/augmented.rs robot_transform) */
extern CLPV_INTERNAL const double clpv_tv_t[36];
/* W1 then W2: n1 (c0, c1), n0 (c0, c1), p (c0, c1) */
extern CLPV_INTERNAL const double clpv_lpv_weights[12];
",
    );
    Ok(h)
}

/// `T_v'` row-major and the weights' coefficients, shared by both subsystems.
fn lpv_shared_tables(c: &mut String, l: &LpvData) -> Result<(), String> {
    let tvt = crate::lpv::augmented::robot_transform().transpose();
    let mut rm = Vec::new();
    for i in 0..6 {
        for j in 0..6 {
            rm.push(tvt[(i, j)]);
        }
    }
    let _ = writeln!(c, "const double clpv_tv_t[36] = {{{}}};", list(&rm)?);
    let wl = [&l.model.w1, &l.model.w2]
        .iter()
        .flat_map(|w| [w.n1.c0, w.n1.c1, w.n0.c0, w.n0.c1, w.p.c0, w.p.c1])
        .collect::<Vec<_>>();
    let _ = writeln!(c, "const double clpv_lpv_weights[12] = {{{}}};", list(&wl)?);
    Ok(())
}

/// A value outside the blocks may move only if it is a constant of the design: the weights'
/// high-frequency gains n1 (D11 = W1's, D12 = W2's); `Err` for any other.
fn check_fixed(
    id: &str,
    sub: crate::lpv::augmented::Subsystem,
    a: &crate::lpv::affine::AffineK,
    l: &LpvData,
) -> Result<(), String> {
    use crate::lpv::augmented::value;
    let (w1, w2) = (&l.model.w1, &l.model.w2);
    for &f in &a.fixed {
        let constant = (f == value::W1 + 2 && w1.n1.is_constant())
            || (f == value::W2 + 2 && w2.n1.is_constant());
        if !constant {
            return Err(format!(
                "controller {id}: scheduled value {f} of the {sub:?} subsystem reaches B, C2 or a D matrix and depends on rho, so K(rho) has no precomputed blocks there (the Rust runtime evaluates the formula; the C numerics do not)"
            ));
        }
    }
    Ok(())
}

/// `static const unsigned` of indices (one 0 when there are none: C has no empty arrays).
fn unsigned_table(c: &mut String, name: &str, x: &[usize]) {
    let v: Vec<String> = x.iter().map(|i| format!("{i}u")).collect();
    let v = if v.is_empty() { vec!["0u".into()] } else { v };
    let _ = writeln!(
        c,
        "static const unsigned {name}[{}] = {{{}}};",
        v.len(),
        v.join(", ")
    );
}

/// The matrices `ms` (each `rows x cols`) side by side.
fn stacked(ms: Vec<&DMatrix<f64>>, rows: usize, cols: usize) -> DMatrix<f64> {
    let mut all = DMatrix::zeros(rows, cols * ms.len().max(1));
    for (i, x) in ms.iter().enumerate() {
        all.columns_mut(i * cols, cols).copy_from(*x);
    }
    all
}

/// The tables of subsystem `sub` (the `k`-th part) into `c`; its `clpv_lpv_part` initialiser.
fn part_tables(
    c: &mut String,
    k: usize,
    sub: crate::lpv::augmented::Subsystem,
    a: &crate::lpv::affine::AffineK,
) -> Result<String, String> {
    use crate::lpv::augmented::N_VALUES;
    let (rows, cols) = sub.channels();
    let m = rows.len();
    let n = 4 * m;
    let p = format!("clpv_lpv_p{k}");
    unsigned_table(c, &format!("{p}_rows"), rows);
    unsigned_table(c, &format!("{p}_cols"), cols);
    let _ = writeln!(
        c,
        "static const double {p}_v0[{N_VALUES}] = {{{}}};",
        list(&a.v0)?
    );
    unsigned_table(c, &format!("{p}_fixed"), &a.fixed);
    matrix(c, &format!("{p}_ak0"), &a.ak0)?;
    matrix(c, &format!("{p}_ck0"), &a.ck0)?;
    matrix(c, &format!("{p}_bk"), &a.bk)?;
    let tv = crate::lpv::augmented::robot_transform();
    let tvp = DMatrix::from_fn(8, m, |r, ii| if r < 6 { tv[(cols[ii], r)] } else { 0.0 });
    matrix(c, &format!("{p}_tv"), &tvp)?;
    let ak: Vec<usize> = a.a_terms.iter().map(|t| t.0).collect();
    unsigned_table(c, &format!("{p}_a_k"), &ak);
    let a_p = stacked(a.a_terms.iter().map(|t| &t.1).collect(), n, n);
    matrix(c, &format!("{p}_a_p"), &a_p)?;
    let cl: Vec<usize> = a.c_terms.iter().map(|t| t.0).collect();
    unsigned_table(c, &format!("{p}_c_l"), &cl);
    let c_ll = stacked(a.c_terms.iter().map(|t| &t.1).collect(), n, n);
    matrix(c, &format!("{p}_c_ll"), &c_ll)?;
    let c_gl = stacked(a.c_terms.iter().map(|t| &t.2).collect(), m, n);
    matrix(c, &format!("{p}_c_gl"), &c_gl)?;
    let ql: Vec<usize> = a.q_terms.iter().map(|t| t.0).collect();
    let ql2: Vec<usize> = a.q_terms.iter().map(|t| t.1).collect();
    unsigned_table(c, &format!("{p}_q_l"), &ql);
    unsigned_table(c, &format!("{p}_q_l2"), &ql2);
    let q = stacked(a.q_terms.iter().map(|t| &t.2).collect(), n, n);
    matrix(c, &format!("{p}_q"), &q)?;
    Ok(format!(
        "    {{{}, {m}u, {n}u, {p}_rows, {p}_cols, {p}_v0, {}u, {p}_fixed, {p}_ak0, {p}_ck0, {p}_bk, {p}_tv,\n     {}u, {p}_a_k, {p}_a_p, {}u, {p}_c_l, {p}_c_ll, {p}_c_gl, {}u, {p}_q_l, {p}_q_l2, {p}_q}}",
        c_literal(&format!("{sub:?}").to_lowercase()),
        a.fixed.len(),
        a.a_terms.len(),
        a.c_terms.len(),
        a.q_terms.len(),
    ))
}

/// Packages the controller FMU of an artifact as `models::controller::export_as` does, plus,
/// in FMI 2.0, its C sources (`c_sources`) and the libraries compiled from them for
/// `platforms`. Without either the FMU is exactly `export_as`'s; with either, an artifact
/// whose law has no C numerics is refused ([`controller_sources`]). FMI 3.0 FMUs never carry
/// sources yet (they need `sources/buildDescription.xml`).
pub fn export_with_c(
    artifact_text: &str,
    runtime: &std::path::Path,
    out_dir: &std::path::Path,
    fmi_version: crate::fmi::FmiVersion,
    c_sources: bool,
    platforms: &[String],
) -> Result<(std::path::PathBuf, ControllerSpec), String> {
    use crate::models::controller::{export_as, ARTIFACT_RESOURCE};
    if (!c_sources && platforms.is_empty()) || fmi_version != crate::fmi::FmiVersion::Fmi2 {
        return export_as(artifact_text, runtime, out_dir, fmi_version);
    }
    let spec = ControllerSpec::from_artifact_text(artifact_text)?;
    let files = controller_sources(&spec)?;
    let extras = super::c_extras(files, &spec.info.model_identifier, platforms)?;
    let path = crate::fmu::write_fmu_with(
        &crate::fmu::FmuContents {
            info: &spec.info,
            binary: runtime,
            resources: vec![(
                ARTIFACT_RESOURCE.to_string(),
                artifact_text.as_bytes().to_vec(),
            )],
            fmi_version,
        },
        &extras,
        out_dir,
    )?;
    Ok((path, spec))
}

/// Whether the artifact's law has C numerics ([`controller_sources`] accepts it): the PI and
/// the LPV laws without a designed anti-windup compensator.
pub fn has_c_numerics(spec: &ControllerSpec) -> bool {
    match &spec.artifact.controller {
        ControllerData::Pi(_) => true,
        ControllerData::Pi3(_) => false,
        ControllerData::Lpv(l) => {
            l.anti_windup.is_none()
                && (WORLD_FRAME_IN_C || l.model.frame == crate::lpv::augmented::Frame::Rotating)
        }
    }
}
