//! The rover plants' variable table: one table per FMU gives get/set, both model descriptions
//! and the GUID. For the paper's `TwoRoverPlant` it is the table it always had, variable for
//! variable (the golden model descriptions check it).

use super::spec::PlantSpec;
use crate::fmi::model::{Variable, VariableTable};
use crate::fmi::ModelInfo;

/// Value references, resolved once from the table by name (indices into the values of their
/// type).
pub(super) struct Vrs {
    pub m_nom: Vec<usize>,
    pub inertia_nom: Vec<usize>,
    pub b_nom: usize,
    pub b_theta_nom: usize,
    pub v_max: [usize; 2],
    pub a_max: [usize; 2],
    pub noise: [usize; 2],
    /// Integer parameters.
    pub seed: usize,
    pub delay: usize,
    /// Boolean parameters.
    pub nominal: usize,
    pub comp: usize,
    pub m: Vec<usize>,
    pub inertia: Vec<usize>,
    pub b: usize,
    pub b_theta: usize,
    pub k: usize,
    /// The drive parameters (Boolean `differential_drive`, Real `control_point_offset`), when
    /// the FMU has them.
    pub drive: Option<(usize, usize)>,
    pub c0: Vec<usize>,
    pub v_cmd: Vec<usize>,
    pub r: Vec<usize>,
    pub v: Vec<usize>,
    pub c: Vec<usize>,
}

/// A plant FMU's static description and value references.
pub(super) struct PlantInfo {
    pub info: ModelInfo,
    pub vrs: Vrs,
    pub spec: &'static PlantSpec,
}

/// A robot-space coordinate: name, unit, rate unit, description.
type Coord = (String, &'static str, &'static str, String);

/// Robot-space coordinates of rover `i` (from 1).
fn robot(i: usize, drive: bool) -> [Coord; 3] {
    let point = if drive {
        " (of its control point with differential drive)"
    } else {
        ""
    };
    [
        (
            format!("x{i}"),
            "m",
            "m/s",
            format!("rover {i} x position{point}"),
        ),
        (
            format!("y{i}"),
            "m",
            "m/s",
            format!("rover {i} y position{point}"),
        ),
        (
            format!("theta{i}"),
            "rad",
            "rad/s",
            format!("rover {i} heading"),
        ),
    ]
}

/// The variable table by group, in the order of the table (value references follow it): the
/// body, the initial pose, realism, differential drive, then the commands and the measurements.
pub(super) fn build(spec: &'static PlantSpec, doc_html: String) -> PlantInfo {
    let mut vars = body_parameters(spec);
    let c0_first = vars.len();
    vars.extend(initial_pose(spec));
    vars.extend(realism_parameters(spec));
    if spec.drive_option {
        vars.extend(drive_parameters());
    }
    let coords: Vec<_> = (1..=spec.robots)
        .flat_map(|i| robot(i, spec.drive_option))
        .collect();
    vars.extend(inputs_and_outputs(spec, &coords));
    // Outputs depend on the state only (no direct feedthrough from v_cmd); initially, r and c
    // follow from the initial cluster pose, v starts at rest.
    let c0_idx: Vec<usize> = (c0_first..c0_first + spec.cluster.len()).collect();
    for v in vars.iter_mut() {
        if v.name.starts_with("r.") || v.name.starts_with("c.") {
            v.initial_dependencies = c0_idx.clone();
        }
    }
    let table = VariableTable::new(vars).expect("plant variable table is valid");
    let vrs = resolve(&table, spec, &coords);
    let info = ModelInfo {
        model_identifier: spec.identifier.into(),
        model_name: spec.identifier.into(),
        description: spec.description.into(),
        variables: table,
        default_experiment: crate::models::PAPER_EXPERIMENT,
        documentation_html: doc_html,
        guid_salt: String::new(),
        variable_step: true,
    };
    PlantInfo { info, vrs, spec }
}

/// The body: masses, inertias, friction, the inner loop's bandwidth and its friction
/// compensation (section I.B of the paper).
fn body_parameters(spec: &PlantSpec) -> Vec<Variable> {
    let n = spec.robots;
    let all = if n == 2 { "both rovers" } else { "every rover" };
    let mut vars = Vec::new();
    for i in 1..=n {
        vars.push(Variable::real_parameter(
            &format!("m{i}"),
            1.0,
            Some("kg"),
            &format!("mass of rover {i}"),
        ));
    }
    for i in 1..=n {
        vars.push(Variable::real_parameter(
            &format!("I{i}"),
            0.1,
            Some("kg.m2"),
            &format!("yaw inertia of rover {i}"),
        ));
    }
    vars.extend([
        Variable::real_parameter("b", 0.0, Some("N.s/m"), &format!("viscous friction on translation ({all})")),
        Variable::real_parameter("b_theta", 0.0, Some("N.m.s/rad"), &format!("viscous friction on rotation ({all})")),
        Variable::real_parameter("K", 20.0, Some("1/s"), "inner velocity-loop bandwidth: v/v_cmd = K/(s+K) per channel"),
        Variable::boolean_parameter(
            "friction_compensation",
            true,
            "the inner loop cancels the friction (Gamma = b v + A K (v_cmd - v)); if false, Gamma = A K (v_cmd - v)",
        ),
    ]);
    vars
}

/// The initial cluster pose `c0.*`, with its range.
fn initial_pose(spec: &PlantSpec) -> Vec<Variable> {
    let mut vars = Vec::new();
    for (k, (name, unit, _)) in spec.cluster.iter().enumerate() {
        let (min, max) = spec.pose_range[k];
        let mut p = Variable::real_parameter(
            &format!("c0.{name}"),
            spec.c0_start[k],
            Some(unit),
            spec.c0_descriptions[k],
        );
        (p.min, p.max) = (Some(min), Some(max));
        vars.push(p);
    }
    vars
}

/// Realism, off by default: the inner loop's nominal body, actuator limits, sensor noise and
/// delay (see crate::plant).
fn realism_parameters(spec: &PlantSpec) -> Vec<Variable> {
    let n = spec.robots;
    let mut vars = Vec::new();
    let nominal_names: Vec<String> = (1..=n)
        .map(|i| format!("m{i}_nom"))
        .chain((1..=n).map(|i| format!("I{i}_nom")))
        .collect();
    vars.push(Variable::boolean_parameter("inner_loop_nominal", false, &format!("if true, the inner loop is tuned for the nominal body {}, b_nom, b_theta_nom instead of the true one (false: the paper's law, which knows m, I and b)", nominal_names.join(", "))));
    for i in 1..=n {
        vars.push(Variable::real_parameter(
            &format!("m{i}_nom"),
            1.0,
            Some("kg"),
            &format!("mass of rover {i} the inner loop is tuned for (the true one is m{i})"),
        ));
    }
    for i in 1..=n {
        vars.push(Variable::real_parameter(
            &format!("I{i}_nom"),
            0.1,
            Some("kg.m2"),
            &format!("yaw inertia of rover {i} the inner loop is tuned for (the true one is I{i})"),
        ));
    }
    vars.extend([
        Variable::real_parameter("b_nom", 0.0, Some("N.s/m"), "translational friction the inner loop compensates (the true one is b)"),
        Variable::real_parameter("b_theta_nom", 0.0, Some("N.m.s/rad"), "rotational friction the inner loop compensates (the true one is b_theta)"),
        Variable::real_parameter("v_max_translation", 0.0, Some("m/s"), "limit of the commanded x and y velocities of each rover (0: none)"),
        Variable::real_parameter("v_max_rotation", 0.0, Some("rad/s"), "limit of the commanded heading rate of each rover (0: none)"),
        Variable::real_parameter("a_max_translation", 0.0, Some("m/s2"), "limit of the x and y accelerations of each rover (0: none)"),
        Variable::real_parameter("a_max_rotation", 0.0, Some("rad/s2"), "limit of the angular acceleration of each rover (0: none)"),
        Variable::real_parameter("noise_position", 0.0, Some("m"), "standard deviation of the Gaussian noise on each measured position x, y (r.* and c.*; 0: none)"),
        Variable::real_parameter("noise_heading", 0.0, Some("rad"), "standard deviation of the Gaussian noise on each measured heading (0: none)"),
        Variable::integer_parameter("noise_seed", 1, "seed of the measurement noise: the same seed gives the same noise"),
        Variable::integer_parameter("delay_steps", 0, "the measured outputs (r.*, v.*, c.*) are those of this many communication steps ago (0: none)"),
    ]);
    vars
}

/// Differential drive, for the plants that offer it ([`PlantSpec::drive_option`]).
fn drive_parameters() -> [Variable; 2] {
    [
        Variable::boolean_parameter("differential_drive", false, "if true, every rover is differential-drive (a unicycle): the point control_point_offset ahead of its axle is commanded (v_cmd.x_i, v_cmd.y_i; r.x_i, r.y_i are its position) and the heading follows, theta_i' = (-sin theta_i vx_i + cos theta_i vy_i)/control_point_offset (v_cmd.theta_i unused, no rotation limit); false: holonomic rovers, the paper's plant"),
        Variable::real_parameter("control_point_offset", 0.1, Some("m"), "differential drive: distance l > 0 of the commanded point ahead of the axle centre (unused by holonomic rovers)"),
    ]
}

/// The commands `v_cmd.*` (inputs), then the measurements `r.*`, `v.*`, `c.*` (outputs).
fn inputs_and_outputs(spec: &PlantSpec, coords: &[Coord]) -> Vec<Variable> {
    let mut vars = Vec::new();
    for (name, _, rate_unit, d) in coords {
        let unused = if spec.drive_option && name.starts_with("theta") {
            " (unused with differential drive: the heading follows)"
        } else {
            ""
        };
        vars.push(Variable::real_input(
            &format!("v_cmd.{name}"),
            0.0,
            Some(rate_unit),
            &format!("commanded velocity: {d} rate{unused}"),
        ));
    }
    for (name, unit, _, d) in coords {
        vars.push(Variable::real_output(&format!("r.{name}"), Some(unit), d));
    }
    for (name, _, rate_unit, d) in coords {
        vars.push(Variable::real_output(
            &format!("v.{name}"),
            Some(rate_unit),
            &format!("{d} rate"),
        ));
    }
    for (name, unit, d) in spec.cluster {
        vars.push(Variable::real_output(&format!("c.{name}"), Some(unit), d));
    }
    vars
}

/// The value references the step uses, resolved once by name.
fn resolve(table: &VariableTable, spec: &PlantSpec, coords: &[Coord]) -> Vrs {
    let n = spec.robots;
    let vr = |name: &str| {
        table
            .vr_of(name)
            .unwrap_or_else(|| panic!("no variable {name}")) as usize
    };
    let each =
        |fmt: &dyn Fn(usize) -> String| -> Vec<usize> { (1..=n).map(|i| vr(&fmt(i))).collect() };
    let coord = |prefix: &str| -> Vec<usize> {
        coords
            .iter()
            .map(|(name, ..)| vr(&format!("{prefix}.{name}")))
            .collect()
    };
    let cluster = |prefix: &str| -> Vec<usize> {
        spec.cluster
            .iter()
            .map(|(name, ..)| vr(&format!("{prefix}.{name}")))
            .collect()
    };
    let vrs = Vrs {
        m_nom: each(&|i| format!("m{i}_nom")),
        inertia_nom: each(&|i| format!("I{i}_nom")),
        b_nom: vr("b_nom"),
        b_theta_nom: vr("b_theta_nom"),
        v_max: [vr("v_max_translation"), vr("v_max_rotation")],
        a_max: [vr("a_max_translation"), vr("a_max_rotation")],
        noise: [vr("noise_position"), vr("noise_heading")],
        seed: vr("noise_seed"),
        delay: vr("delay_steps"),
        nominal: vr("inner_loop_nominal"),
        comp: vr("friction_compensation"),
        m: each(&|i| format!("m{i}")),
        inertia: each(&|i| format!("I{i}")),
        b: vr("b"),
        b_theta: vr("b_theta"),
        k: vr("K"),
        drive: spec
            .drive_option
            .then(|| (vr("differential_drive"), vr("control_point_offset"))),
        c0: cluster("c0"),
        v_cmd: coord("v_cmd"),
        r: coord("r"),
        v: coord("v"),
        c: cluster("c"),
    };
    // the step reads the commands as one slice where the set left them
    assert!(
        vrs.v_cmd.windows(2).all(|w| w[1] == w[0] + 1),
        "the v_cmd inputs must be consecutive in the table"
    );
    vrs
}
