//! The C99 sources of a controller FMU (issue 24): the hand-written numerics of its law and
//! the artifact's numbers and the Rust law's constants generated into `clpv_model.h` and
//! `clpv_model.c` next to the variable table (`generated_sources_with`).
//!
//! Only the cluster-space PI has C numerics (`csrc/controller_pi.c`); an LPV artifact is
//! refused with the reason, so that no FMU carries sources that compute something else than
//! its Rust runtime.

use super::{c_double, c_literal, generated_sources_with, RUNTIME_FILES};
use crate::cluster::{CLUSTER_IS_ANGLE, D_MIN};
use crate::lpv::artifact::ControllerData;
use crate::lpv::law::{limited_law_for, ControlLaw};
use crate::models::controller::ControllerSpec;
use std::fmt::Write;

/// The hand-written numerics of the PI controller.
pub const PI_FILE: (&str, &str) = (
    "controller_pi.c",
    include_str!("../../../csrc/controller_pi.c"),
);

/// Every C source of the controller's FMU, generated and hand-written, in a fixed order; `Err`
/// naming the controller and the reason when its law has no C numerics (the LPV laws).
pub fn controller_sources(spec: &ControllerSpec) -> Result<Vec<(String, String)>, String> {
    let id = &spec.info.model_identifier;
    let pi = match &spec.artifact.controller {
        ControllerData::Pi(p) => p,
        ControllerData::Pi3(_) => {
            return Err(format!("controller {id}: the three-rover PI has no C numerics (csrc/ holds the two-rover PI's only), so no C sources or C-built binaries can be exported for it; export it without --c-sources/--c-platform"))
        }
        ControllerData::Lpv(_) => {
            return Err(format!(
                "controller {id}: its LPV law has no C numerics yet (csrc/ holds the PI's only, controller_pi.c), so no C sources or C-built binaries can be exported for it; export it without --c-sources/--c-platform"
            ))
        }
    };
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
    h.push_str("extern CLPV_INTERNAL const double clpv_pi_kp[6];\n");
    h.push_str("extern CLPV_INTERNAL const double clpv_pi_ki[6];\n");
    h.push_str("extern CLPV_INTERNAL const unsigned char clpv_cluster_is_angle[6];\n");
    let list = |x: &[f64; 6]| -> Result<String, String> {
        Ok(x.iter()
            .map(|&v| c_double(v))
            .collect::<Result<Vec<_>, _>>()?
            .join(", "))
    };
    let mut c = String::from("\n/* the artifact's gains (cluster order) */\n");
    let _ = writeln!(c, "const double clpv_pi_kp[6] = {{{}}};", list(&pi.kp)?);
    let _ = writeln!(c, "const double clpv_pi_ki[6] = {{{}}};", list(&pi.ki)?);
    let angles: Vec<&str> = CLUSTER_IS_ANGLE
        .iter()
        .map(|&a| if a { "1" } else { "0" })
        .collect();
    let _ = writeln!(
        c,
        "const unsigned char clpv_cluster_is_angle[6] = {{{}}};",
        angles.join(", ")
    );
    let mut out: Vec<(String, String)> = RUNTIME_FILES
        .iter()
        .map(|(n, t)| (n.to_string(), t.to_string()))
        .collect();
    out.push((PI_FILE.0.to_string(), PI_FILE.1.to_string()));
    out.extend(generated_sources_with(&spec.info, &h, &c)?);
    Ok(out)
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

/// Whether the artifact's law has C numerics ([`controller_sources`] accepts it).
pub fn has_c_numerics(spec: &ControllerSpec) -> bool {
    matches!(spec.artifact.controller, ControllerData::Pi(_))
}
