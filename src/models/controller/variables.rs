//! The controller FMU's variables, from its kind ([`ControllerKind`]): the parameters, the
//! initial state `x0`, the inputs and the outputs with their dependencies, in table order, and
//! the typed value references the model reads and writes, handed out as the variables are
//! added (no name is looked up).

use super::kind::{ControllerKind, SecondDependency};
use super::{CLUSTER, ROBOT};
use crate::cluster::{self, CLUSTER_IS_ANGLE};
use crate::fmi::model::{Variable, VariableTable};
use crate::lpv::law::DEFAULT_BOX_TOLERANCE;
use crate::lpv::sampled::DEFAULT_RHO_TOLERANCE;
use crate::models::vr::{BoolVr, IntVr, RealVr, TableBuilder};

/// The rovers' limits the controller knows, with the plant's names and units.
const LIMITS: [(&str, &str, &str); 4] = [
    ("v_max_translation", "m/s", "limit of the commanded x and y velocities of each rover, as the plant's parameter of that name (0: none); the command never exceeds it"),
    ("v_max_rotation", "rad/s", "limit of the commanded heading rate of each rover, as the plant's parameter of that name (0: none); the command never exceeds it"),
    ("a_max_translation", "m/s2", "limit of the x and y accelerations of each rover, as the plant's parameter (0: none): the command changes by at most this times the step, so that the plant's acceleration limit is never reached"),
    ("a_max_rotation", "rad/s2", "limit of the angular acceleration of each rover, as the plant's parameter (0: none): the command's heading rate changes by at most this times the step"),
];

/// The value references the model reads and writes.
#[derive(Debug)]
pub(super) struct Vrs {
    pub strict: BoolVr,
    pub box_tolerance: RealVr,
    /// `rho_tolerance` (a kind that keeps its scheduled matrices only).
    pub tolerance: Option<RealVr>,
    /// `v_max_translation, v_max_rotation, a_max_translation, a_max_rotation`.
    pub limits: [RealVr; 4],
    pub allocation: IntVr,
    pub anti_windup: IntVr,
    pub out_of_design_status: IntVr,
    pub x0: Vec<RealVr>,
    pub c_ref: [RealVr; 6],
    pub c: [RealVr; 6],
    /// The robot velocities (a kind that reads them only).
    pub v: Option<[RealVr; 6]>,
    pub v_cmd: [RealVr; 6],
    pub v_cmd_cluster: [RealVr; 6],
    pub e: [RealVr; 6],
    pub rho_d: RealVr,
    /// The second scheduling value in use (`rho_theta_c` or `rho_omega`).
    pub rho_second: RealVr,
    pub out_of_design: BoolVr,
    pub scale_shape: RealVr,
    pub scale_pose: RealVr,
}

/// The parameters' value references.
struct Parameters {
    strict: BoolVr,
    box_tolerance: RealVr,
    tolerance: Option<RealVr>,
    limits: [RealVr; 4],
    allocation: IntVr,
    anti_windup: IntVr,
    out_of_design_status: IntVr,
}

/// Six value references and the table positions of their variables (the outputs'
/// dependencies name positions).
struct Six {
    vr: [RealVr; 6],
    at: [usize; 6],
}

/// Adds six Real variables, one per name.
fn six(b: &mut TableBuilder, mut var: impl FnMut(usize) -> Variable) -> Six {
    let mut six = Six {
        vr: [RealVr(0); 6],
        at: [0; 6],
    };
    for k in 0..6 {
        six.at[k] = b.next_position();
        six.vr[k] = b.real(var(k));
    }
    six
}

/// The inputs' value references and positions, and the positions of `x0`.
struct Inputs {
    x0: Vec<usize>,
    c_ref: Six,
    c: Six,
    v: Option<Six>,
}

/// The outputs' value references.
struct Outputs {
    v_cmd: [RealVr; 6],
    v_cmd_cluster: [RealVr; 6],
    e: [RealVr; 6],
    rho_d: RealVr,
    rho_second: RealVr,
    out_of_design: BoolVr,
    scale_shape: RealVr,
    scale_pose: RealVr,
}

/// The variable table of a kind of controller (parameters, `x0`, inputs, outputs) and the
/// value references the model uses.
pub(super) fn table(kind: &dyn ControllerKind) -> Result<(VariableTable, Vrs), String> {
    let mut b = TableBuilder::default();
    let p = parameters(&mut b, kind);
    let (x0, x0_at) = initial_state(&mut b, kind);
    let i = inputs(&mut b, kind, x0_at);
    let o = outputs(&mut b, kind, &i);
    let table = b
        .build()
        .map_err(|e| format!("controller variable table: {e}"))?;
    let vrs = Vrs {
        strict: p.strict,
        box_tolerance: p.box_tolerance,
        tolerance: p.tolerance,
        limits: p.limits,
        allocation: p.allocation,
        anti_windup: p.anti_windup,
        out_of_design_status: p.out_of_design_status,
        x0,
        c_ref: i.c_ref.vr,
        c: i.c.vr,
        v: i.v.map(|v| v.vr),
        v_cmd: o.v_cmd,
        v_cmd_cluster: o.v_cmd_cluster,
        e: o.e,
        rho_d: o.rho_d,
        rho_second: o.rho_second,
        out_of_design: o.out_of_design,
        scale_shape: o.scale_shape,
        scale_pose: o.scale_pose,
    };
    Ok((table, vrs))
}

fn parameters(b: &mut TableBuilder, kind: &dyn ControllerKind) -> Parameters {
    let words = kind.wording();
    let strict = b.boolean(Variable::boolean_parameter(
        "strict_scheduling",
        false,
        words.strict,
    ));
    let mut bt = Variable::real_parameter(
        "box_tolerance",
        DEFAULT_BOX_TOLERANCE,
        None,
        words.box_tolerance,
    );
    bt.min = Some(0.0);
    bt.max = Some(1.0);
    let box_tolerance = b.real(bt);
    let tolerance = kind.rho_tolerance_text().map(|text| {
        let mut t = Variable::real_parameter("rho_tolerance", DEFAULT_RHO_TOLERANCE, None, text);
        t.min = Some(0.0);
        t.max = Some(0.1);
        b.real(t)
    });
    let limits = LIMITS.map(|(name, unit, desc)| {
        let mut v = Variable::real_parameter(name, 0.0, Some(unit), desc);
        v.min = Some(0.0);
        b.real(v)
    });
    let mut a = Variable::integer_parameter(
        "allocation",
        1,
        "how a command beyond the limits is made to fit: 1 (default) the formation's shape (d, phi1, phi2) first, then its pose (xc, yc, theta_c), each scaled along its direction in cluster space; 2 the whole command scaled by one factor",
    );
    a.min = Some(1.0);
    a.max = Some(2.0);
    let allocation = b.integer(a);
    let choice = kind.anti_windup();
    let mut aw = Variable::integer_parameter("anti_windup", choice.default, choice.text);
    aw.min = Some(0.0);
    aw.max = Some(choice.max as f64);
    let anti_windup = b.integer(aw);
    let mut st = Variable::integer_parameter("out_of_design_status", 0, words.out_of_design_status);
    st.min = Some(0.0);
    st.max = Some(2.0);
    Parameters {
        strict,
        box_tolerance,
        tolerance,
        limits,
        allocation,
        anti_windup,
        out_of_design_status: b.integer(st),
    }
}

/// `x0[1..n]` (one array in FMI 3.0); their value references and positions.
fn initial_state(b: &mut TableBuilder, kind: &dyn ControllerKind) -> (Vec<RealVr>, Vec<usize>) {
    let n = kind.n_states();
    let first = b.next_position();
    let vrs = (1..=n)
        .map(|i| {
            let mut v =
                Variable::real_parameter(&format!("x0[{i}]"), 0.0, None, &kind.state_text(i));
            if i == 1 {
                v.array_description = Some(kind.states_text());
            }
            b.real(v)
        })
        .collect();
    (vrs, (first..first + n).collect())
}

/// `c_ref`, `c` and (a kind that reads them) the robot velocities `v`.
fn inputs(b: &mut TableBuilder, kind: &dyn ControllerKind, x0: Vec<usize>) -> Inputs {
    let start = |n: &str| if n == "d" { 1.0 } else { 0.0 };
    let c_ref = six(b, |k| {
        let (n, u, _) = CLUSTER[k];
        Variable::real_input(
            &format!("c_ref.{n}"),
            start(n),
            Some(u),
            &format!("reference of cluster variable {n}"),
        )
    });
    let c = six(b, |k| {
        let (n, u, _) = CLUSTER[k];
        Variable::real_input(
            &format!("c.{n}"),
            start(n),
            Some(u),
            &format!("measured cluster variable {n} (the plant's c.{n})"),
        )
    });
    let v = kind.reads_robot_velocities().then(|| {
        six(b, |k| {
            let (n, u) = ROBOT[k];
            Variable::real_input(
                &format!("v.{n}"),
                0.0,
                Some(u),
                &format!(
                    "measured robot velocity {n} (the plant's v.{n}): gives the heading rate omega"
                ),
            )
        })
    });
    Inputs { x0, c_ref, c, v }
}

/// An output with its dependencies (`ModelStructure`): at initialisation it follows from the
/// inputs it depends on, and (`on_state`) the commands also from the initial state.
fn output(mut v: Variable, deps: Vec<usize>, on_state: bool, x0: &[usize]) -> Variable {
    let mut init = deps.clone();
    if on_state {
        init.extend_from_slice(x0);
    }
    init.sort();
    v.output_dependencies = deps;
    v.initial_dependencies = init;
    v
}

/// The outputs: the commands, the error, the scheduling values in use, `out_of_design` and
/// the command's scale factors.
fn outputs(b: &mut TableBuilder, kind: &dyn ControllerKind, i: &Inputs) -> Outputs {
    // The command depends on the heading (world frame: scheduling; rotating frame: the
    // rotation out) and on d; omega enters A_K only, so the state, not the output.
    let rho = [i.c.at[cluster::idx::THETA_C], i.c.at[cluster::idx::D]];
    // The LPV command depends on the inputs only through the scheduling (`C_K(rho)`,
    // `D_K = 0`); the PI's has direct feedthrough of the error.
    let v_cmd_deps: Vec<usize> = if kind.command_feeds_error_through() {
        i.c_ref.at.iter().chain(i.c.at.iter()).copied().collect()
    } else {
        rho.to_vec()
    };
    let (v_cmd, v_cmd_cluster) = commands(b, i, &rho, &v_cmd_deps);
    let e = errors(b, i);
    let (rho_d, rho_second, out_of_design) = scheduling(b, kind, i, &rho);
    let [scale_shape, scale_pose] = [
        ("command_scale_shape", "the shape part (d, phi1, phi2)"),
        ("command_scale_pose", "the pose part (xc, yc, theta_c)"),
    ]
    .map(|(name, what)| {
        let v = Variable::real_output(
            name,
            None,
            &format!("the factor in [0, 1] by which {what} of the command was scaled to fit the limits (1: it fits)"),
        );
        b.real(output(v, v_cmd_deps.clone(), true, &i.x0))
    });
    Outputs {
        v_cmd,
        v_cmd_cluster,
        e,
        rho_d,
        rho_second,
        out_of_design,
        scale_shape,
        scale_pose,
    }
}

/// `v_cmd` (depending on `v_cmd_deps`) and `v_cmd_cluster = J v_cmd` (on the scheduling
/// values `rho` too).
fn commands(
    b: &mut TableBuilder,
    i: &Inputs,
    rho: &[usize; 2],
    v_cmd_deps: &[usize],
) -> ([RealVr; 6], [RealVr; 6]) {
    let v_cmd = six(b, |k| {
        let (n, u) = ROBOT[k];
        let v = Variable::real_output(
            &format!("v_cmd.{n}"),
            Some(u),
            &format!("robot-space velocity command {n} (to the plant's v_cmd.{n})"),
        );
        output(v, v_cmd_deps.to_vec(), true, &i.x0)
    });
    let mut cluster_deps = v_cmd_deps.to_vec();
    for r in rho {
        if !cluster_deps.contains(r) {
            cluster_deps.push(*r);
        }
    }
    cluster_deps.sort();
    let v_cmd_cluster = six(b, |k| {
        let (n, _, u) = CLUSTER[k];
        let v = Variable::real_output(
            &format!("v_cmd_cluster.{n}"),
            Some(u),
            &format!("cluster-space control action J v_cmd, channel {n}"),
        );
        output(v, cluster_deps.clone(), true, &i.x0)
    });
    (v_cmd.vr, v_cmd_cluster.vr)
}

/// The wrapped tracking error `e = c_ref - c`.
fn errors(b: &mut TableBuilder, i: &Inputs) -> [RealVr; 6] {
    six(b, |k| {
        let (n, u, _) = CLUSTER[k];
        let v = error_variable(n, u, CLUSTER_IS_ANGLE[k]);
        output(v, vec![i.c_ref.at[k], i.c.at[k]], false, &i.x0)
    })
    .vr
}

/// The tracking error output `e.<n>` of cluster variable `n` (unit `u`), wrapped if an angle;
/// for two and three rovers alike.
pub(super) fn error_variable(n: &str, u: &'static str, angle: bool) -> Variable {
    let wrap = if angle { ", wrapped to (-pi, pi]" } else { "" };
    Variable::real_output(
        &format!("e.{n}"),
        Some(u),
        &format!("tracking error c_ref.{n} - c.{n}{wrap}"),
    )
}

/// `rho_d`, the kind's second scheduling value and `out_of_design`.
fn scheduling(
    b: &mut TableBuilder,
    kind: &dyn ControllerKind,
    i: &Inputs,
    rho: &[usize; 2],
) -> (RealVr, RealVr, BoolVr) {
    let words = kind.wording();
    // what the scheduling values and out_of_design depend on
    let mut sched = rho.to_vec();
    if let Some(v) = &i.v {
        sched.extend_from_slice(&v.at);
    }
    sched.sort();
    let rho_d = b.real(output(
        Variable::real_output("rho_d", Some("m"), words.rho_d),
        vec![i.c.at[cluster::idx::D]],
        false,
        &i.x0,
    ));
    let second = kind.second_output();
    let second_deps = match second.depends_on {
        SecondDependency::Heading => vec![i.c.at[cluster::idx::THETA_C]],
        SecondDependency::Scheduling => sched.clone(),
    };
    let rho_second = b.real(output(
        Variable::real_output(second.name, Some(second.unit), second.text),
        second_deps,
        false,
        &i.x0,
    ));
    let out_of_design = b.boolean(output(
        Variable::boolean_output("out_of_design", words.out_of_design),
        sched,
        false,
        &i.x0,
    ));
    (rho_d, rho_second, out_of_design)
}

#[cfg(test)]
mod tests {
    use super::super::ControllerSpec;
    use crate::fmi::model::VarType;

    /// The value references handed out name the variables the model means, for every preset
    /// kind (the names are read here only, never at run time).
    #[test]
    fn each_value_reference_names_its_variable() {
        let dir = format!("{}/controllers", env!("CARGO_MANIFEST_DIR"));
        let mut presets: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.to_string_lossy().ends_with(".controller.json"))
            .collect();
        presets.sort();
        assert!(presets.len() >= 5, "{presets:?}");
        for p in presets {
            let spec =
                ControllerSpec::from_artifact_text(&std::fs::read_to_string(&p).unwrap()).unwrap();
            let super::super::Layout::Two(v) = &spec.layout else {
                continue; // the three-rover PI: its own table (three.rs)
            };
            let (t, v) = (&spec.info.variables, v.as_ref());
            let name = |ty: VarType, vr: usize| t.get(ty, vr as u32).unwrap().name.clone();
            let real = |vr: super::RealVr| name(VarType::Real, vr.0);
            assert_eq!(name(VarType::Boolean, v.strict.0), "strict_scheduling");
            assert_eq!(name(VarType::Boolean, v.out_of_design.0), "out_of_design");
            assert_eq!(name(VarType::Integer, v.allocation.0), "allocation");
            assert_eq!(name(VarType::Integer, v.anti_windup.0), "anti_windup");
            assert_eq!(
                name(VarType::Integer, v.out_of_design_status.0),
                "out_of_design_status"
            );
            assert_eq!(real(v.box_tolerance), "box_tolerance");
            assert_eq!(
                v.tolerance.map(real).as_deref(),
                t.vr_of("rho_tolerance").map(|_| "rho_tolerance")
            );
            for (k, (n, ..)) in super::super::CLUSTER.iter().enumerate() {
                assert_eq!(real(v.c_ref[k]), format!("c_ref.{n}"));
                assert_eq!(real(v.c[k]), format!("c.{n}"));
                assert_eq!(real(v.e[k]), format!("e.{n}"));
                assert_eq!(real(v.v_cmd_cluster[k]), format!("v_cmd_cluster.{n}"));
            }
            for (k, (n, _)) in super::super::ROBOT.iter().enumerate() {
                assert_eq!(real(v.v_cmd[k]), format!("v_cmd.{n}"));
                if let Some(vel) = &v.v {
                    assert_eq!(real(vel[k]), format!("v.{n}"));
                }
            }
            assert_eq!(v.v.is_some(), spec.rotating, "{}", p.display());
            for (i, x) in v.x0.iter().enumerate() {
                assert_eq!(real(*x), format!("x0[{}]", i + 1));
            }
            assert_eq!(real(v.rho_d), "rho_d");
            let second = if spec.rotating {
                "rho_omega"
            } else {
                "rho_theta_c"
            };
            assert_eq!(real(v.rho_second), second);
            for (k, (n, ..)) in super::LIMITS.iter().enumerate() {
                assert_eq!(real(v.limits[k]), *n);
            }
            assert_eq!(real(v.scale_shape), "command_scale_shape");
            assert_eq!(real(v.scale_pose), "command_scale_pose");
        }
    }
}
