//! The FMI 3.0 `modelDescription.xml` of a model, from the same [`ModelInfo`] as the FMI 2.0
//! one (FMI 3.0 section 2.4): typed variables (`Float64`, `Int32`, `Boolean`, `String`), the
//! runs the table marks as arrays as one array variable with a `Dimension`
//! ([`crate::fmi::model::VariableTable::layout3`]), value references unique over all
//! variables, `instantiationToken` = the content hash (the FMI 2.0 GUID), and `ModelStructure`
//! with `Output` and `InitialUnknown` dependencies given by value reference.
//!
//! Element order follows `fmi3ModelDescription.xsd`: CoSimulation, UnitDefinitions,
//! LogCategories, DefaultExperiment, ModelVariables, ModelStructure.

use super::description::{is_initial_unknown, Md, Range, VarHead};
use crate::fmi::model::{Causality, Layout3, ModelInfo, Start, VarType, Variable};
use crate::fmi::FmiVersion;
use serde::Serialize;

#[derive(Serialize)]
struct Cs {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    directional: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    adjoint: bool,
    #[serde(rename = "@providesPerElementDependencies")]
    per_element: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    early_return: bool,
    #[serde(rename = "@hasEventMode")]
    event_mode: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    evaluate_discrete_states: bool,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "$value")]
    vars: Vec<Var>,
}

/// One variable element; the element name is its type.
#[derive(Serialize)]
enum Var {
    Float64(Typed),
    Int32(Typed),
    Boolean(Typed),
    String(Typed),
}

#[derive(Serialize)]
struct Typed {
    #[serde(flatten)]
    head: VarHead,
    #[serde(flatten)]
    range: Range,
    /// Numbers and Booleans: the start value, or the array's start values space-separated.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    /// Strings: one `Start` element per value.
    #[serde(rename = "Start", skip_serializing_if = "Vec::is_empty")]
    string_start: Vec<StringStart>,
    #[serde(rename = "Dimension", skip_serializing_if = "Option::is_none")]
    dimension: Option<Dimension>,
}

#[derive(Serialize)]
struct StringStart {
    #[serde(rename = "@value")]
    value: String,
}

#[derive(Serialize)]
struct Dimension {
    #[serde(rename = "@start")]
    start: usize,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Output", skip_serializing_if = "Vec::is_empty")]
    outputs: Vec<Unknown>,
    #[serde(rename = "InitialUnknown", skip_serializing_if = "Vec::is_empty")]
    initial_unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@dependencies")]
    dependencies: String,
}

fn start_text(s: &Start) -> Option<String> {
    match s {
        Start::Real(x) => Some(format!("{x}")),
        Start::Integer(x) => Some(x.to_string()),
        Start::Boolean(x) => Some(x.to_string()),
        Start::String(_) => None,
    }
}

fn element(entries: &[Variable], name: &str, vr: u32, array: Option<&str>) -> Var {
    let v = &entries[0];
    let starts: Vec<&Start> = entries.iter().filter_map(|e| e.start.as_ref()).collect();
    let start = (!starts.is_empty() && v.vtype != VarType::String).then(|| {
        starts
            .iter()
            .filter_map(|s| start_text(s))
            .collect::<Vec<_>>()
            .join(" ")
    });
    let string_start = starts
        .iter()
        .filter_map(|s| match s {
            Start::String(x) => Some(StringStart { value: x.clone() }),
            _ => None,
        })
        .collect();
    // the table's texts name FMI 2.0 calls and statuses; here they are FMI 3.0's
    let description = FmiVersion::Fmi3
        .words()
        .own_words(array.unwrap_or(&v.description));
    let typed = Typed {
        head: VarHead::of(v, name, vr, description),
        range: Range::of(v),
        start,
        string_start,
        dimension: array.map(|_| Dimension {
            start: entries.len(),
        }),
    };
    match v.vtype {
        VarType::Real => Var::Float64(typed),
        VarType::Integer => Var::Int32(typed),
        VarType::Boolean => Var::Boolean(typed),
        VarType::String => Var::String(typed),
    }
}

/// Table indices to FMI 3.0 value references, each once, in order.
fn deps(layout: &Layout3, list: &[usize]) -> String {
    let mut seen = Vec::new();
    for &i in list {
        let vr = layout.vars[layout.of_entry[i]].vr;
        if !seen.contains(&vr) {
            seen.push(vr);
        }
    }
    seen.iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The complete FMI 3.0 `modelDescription.xml` text of a model.
pub fn model_description_xml3(info: &ModelInfo) -> String {
    let entries = info.variables.variables();
    let layout = info.variables.layout3();
    // "s" for the independent variable time
    let used_units: std::collections::BTreeSet<&str> =
        entries.iter().filter_map(|v| v.unit).chain(["s"]).collect();
    let elements = (
        co_simulation(info),
        ModelVariables {
            vars: variables(entries, &layout),
        },
        model_structure(entries, &layout),
    );
    Md::new(info, FmiVersion::Fmi3, &used_units, elements).text()
}

/// `CoSimulation`: what this runtime offers (state get/set and serialisation) and does not
/// (derivatives, intermediate update, early return, event mode).
fn co_simulation(info: &ModelInfo) -> Cs {
    Cs {
        model_identifier: info.model_identifier.clone(),
        needs_execution_tool: false,
        once_per_process: false,
        get_set_state: true,
        serialize_state: true,
        directional: false,
        adjoint: false,
        per_element: false,
        variable_step: info.variable_step,
        max_output_derivative_order: 0,
        intermediate_update: false,
        early_return: false,
        event_mode: false,
        evaluate_discrete_states: false,
    }
}

/// The variable elements in value-reference order: `time` (the independent variable, FMI 3.0
/// section 2.4.7.5), then one element per run of the layout (an array or a scalar).
fn variables(entries: &[Variable], layout: &Layout3) -> Vec<Var> {
    layout
        .vars
        .iter()
        .map(|v| {
            if v.independent {
                return Var::Float64(Typed {
                    head: VarHead {
                        name: v.name.clone(),
                        vr: v.vr,
                        description: "simulation time".into(),
                        causality: "independent",
                        variability: "continuous",
                        initial: None,
                    },
                    range: Range {
                        unit: Some("s"),
                        min: None,
                        max: None,
                    },
                    start: None,
                    string_start: vec![],
                    dimension: None,
                });
            }
            element(
                &entries[v.first..v.first + v.len],
                &v.name,
                v.vr,
                v.array.as_deref(),
            )
        })
        .collect()
}

/// `ModelStructure`: the outputs, then (FMI 3.0 section 2.4.8) the initial unknowns, each
/// with its dependencies by value reference, ordered by value reference.
fn model_structure(entries: &[Variable], layout: &Layout3) -> ModelStructure {
    let unknowns = |keep: fn(&Variable) -> bool, list: fn(&Variable) -> &[usize]| -> Vec<Unknown> {
        layout
            .vars
            .iter()
            .filter(|v| !v.independent && keep(&entries[v.first]))
            .map(|v| Unknown {
                vr: v.vr,
                dependencies: deps(layout, list(&entries[v.first])),
            })
            .collect()
    };
    ModelStructure {
        outputs: unknowns(
            |e| e.causality == Causality::Output,
            |e| &e.output_dependencies,
        ),
        initial_unknowns: unknowns(is_initial_unknown, |e| &e.initial_dependencies),
    }
}
