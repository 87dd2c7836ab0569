//! The communication step of an SSD: the OSP annotation on `ssd:DefaultExperiment`,
//! OMSimulator's fixed-step master on the system, or the FMUs' own default experiment.

use super::{number, unsupported};
use crate::cosim::ssp::xml::Element;
use crate::cosim::ssp::{NS_OMS, NS_OSP, NS_SSC, NS_SSD, OMS_ANNOTATION, OSP_ANNOTATION};
use std::path::PathBuf;

fn positive_step(e: &Element, key: &str) -> Result<f64, String> {
    let h = number(e, key)?;
    if !(h > 0.0) {
        return Err(format!("{} {key} must be > 0", e.label()));
    }
    Ok(h)
}

/// The OSP fixed-step annotation's `baseStepSize` (the one libcosim reads), if present.
pub(super) fn step_annotation(default_experiment: &Element) -> Result<Option<f64>, String> {
    let mut step = None;
    for a in &default_experiment.children {
        if !a.is(NS_SSD, "Annotations") {
            return Err(unsupported(a, "<ssd:DefaultExperiment>"));
        }
        for ann in &a.children {
            if !(ann.is(NS_SSC, "Annotation") && ann.attr("type") == Some(OSP_ANNOTATION)) {
                continue; // another tool's annotation
            }
            for alg in &ann.children {
                if alg.is(NS_OSP, "Algorithm") {
                    for f in &alg.children {
                        if f.is(NS_OSP, "FixedStepAlgorithm") {
                            step = Some(positive_step(f, "baseStepSize")?);
                        } else {
                            return Err(format!(
                                "{}: only a fixed-step algorithm is supported",
                                f.label()
                            ));
                        }
                    }
                }
            }
        }
    }
    Ok(step)
}

/// OMSimulator's master settings on the system (`ssc:Annotation type="org.openmodelica"`, its
/// `oms:SimulationInformation`, directly or inside `oms:Annotations`): the step of an
/// `oms:FixedStepMaster`; a variable-step master is refused (this master keeps one step).
pub(super) fn oms_step_annotation(annotations: &Element) -> Result<Option<f64>, String> {
    let mut step = None;
    for ann in &annotations.children {
        if !(ann.is(NS_SSC, "Annotation") && ann.attr("type") == Some(OMS_ANNOTATION)) {
            continue;
        }
        let mut infos: Vec<&Element> = Vec::new();
        for c in &ann.children {
            if c.is(NS_OMS, "SimulationInformation") {
                infos.push(c);
            } else if c.is(NS_OMS, "Annotations") {
                infos.extend(
                    c.children
                        .iter()
                        .filter(|x| x.is(NS_OMS, "SimulationInformation")),
                );
            }
        }
        for info in infos {
            for m in &info.children {
                if m.is(NS_OMS, "FixedStepMaster") {
                    step = Some(positive_step(m, "stepSize")?);
                } else if m.ns == NS_OMS && m.name.starts_with("VariableStep") {
                    return Err(format!(
                        "{} on <ssd:System>: only a fixed communication step is supported",
                        m.label()
                    ));
                }
            }
        }
    }
    Ok(step)
}

/// With no annotation, the step the FMUs themselves give (`DefaultExperiment stepSize`), when
/// every component that gives one gives the same: the package then says nothing this master
/// would have to guess.
pub(super) fn fmu_step(components: &[(String, PathBuf)]) -> Result<(f64, String), String> {
    let mut given: Vec<(String, f64)> = Vec::new();
    for (name, fmu) in components {
        let md = crate::cosim::ModelDescription::read_from_fmu(fmu)?;
        if let Some(h) = md.default_experiment.and_then(|d| d.step_size) {
            given.push((name.clone(), h));
        }
    }
    let how = format!(
        "add <ssc:Annotation type=\"{OSP_ANNOTATION}\"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"...\"/></osp:Algorithm></ssc:Annotation> to <ssd:DefaultExperiment>'s <ssd:Annotations>"
    );
    match given.first() {
        None => Err(format!(
            "no communication step: no annotation gives one and no FMU's DefaultExperiment has a stepSize; {how}"
        )),
        Some((_, h)) if given.iter().all(|(_, x)| x == h) && *h > 0.0 => Ok((
            *h,
            format!(
                "the DefaultExperiment stepSize of {}",
                given
                    .iter()
                    .map(|(n, _)| n.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )),
        Some(_) => Err(format!(
            "no communication step: no annotation gives one and the FMUs' DefaultExperiment stepSizes differ ({}); {how}",
            given
                .iter()
                .map(|(n, h)| format!("{n}: {h} s"))
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}
