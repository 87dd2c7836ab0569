//! Reading an FMI 3.0 `modelDescription.xml` into the importer's [`ModelDescription`], so that
//! the plan and the masters see FMI 2.0 and FMI 3.0 FMUs alike.
//!
//! FMI 3.0 (section 2.4) types its variables by element (`<Float64>`, `<Int32>`, ...), numbers
//! value references over all variables, gives arrays a `<Dimension>`, and lists `ModelStructure`
//! unknowns and dependencies by value reference; they are turned into the FMI 2.0 shape here
//! (`Float64` as Real, `Int32` as Integer, dependencies as 1-based indices). The types the
//! importer cannot transfer (Float32, the 8/16/64-bit and unsigned integers, Binary, Clock,
//! Enumeration) are listed in [`ModelDescription::unsupported`] and not offered as variables.

use super::description::{
    CoSimulationXml, DefaultExperimentXml, ModelDescription, ModelStructureXml, ModelVariablesXml,
    ScalarVariableXml, TypeXml, UnknownXml, UnknownsXml,
};
use serde::Deserialize;

#[derive(Debug, Deserialize)]
struct Md3 {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@instantiationToken", default)]
    token: String,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@generationTool")]
    generation_tool: Option<String>,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<CoSimulationXml>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<DefaultExperimentXml>,
    #[serde(rename = "ModelVariables", default)]
    model_variables: Vars3,
    #[serde(rename = "ModelStructure", default)]
    model_structure: Structure3,
}

#[derive(Debug, Deserialize, Default)]
struct Vars3 {
    #[serde(rename = "$value", default)]
    vars: Vec<Var3>,
}

#[derive(Debug, Deserialize)]
enum Var3 {
    Float32(Typed3),
    Float64(Typed3),
    Int8(Typed3),
    UInt8(Typed3),
    Int16(Typed3),
    UInt16(Typed3),
    Int32(Typed3),
    UInt32(Typed3),
    Int64(Typed3),
    UInt64(Typed3),
    Boolean(Typed3),
    String(Typed3),
    Binary(Typed3),
    Enumeration(Typed3),
    Clock(Typed3),
}

#[derive(Debug, Deserialize)]
struct Typed3 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@causality", default = "default_causality")]
    causality: String,
    #[serde(rename = "@variability")]
    variability: Option<String>,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@start")]
    start: Option<String>,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "Dimension", default)]
    dimensions: Vec<Dim3>,
    #[serde(rename = "Start", default)]
    string_starts: Vec<StringStart3>,
}

#[derive(Debug, Deserialize)]
struct Dim3 {
    #[serde(rename = "@start")]
    start: Option<usize>,
    #[serde(rename = "@valueReference")]
    value_reference: Option<u32>,
}

#[derive(Debug, Deserialize)]
struct StringStart3 {
    #[serde(rename = "@value")]
    value: String,
}

#[derive(Debug, Deserialize, Default)]
struct Structure3 {
    #[serde(rename = "$value", default)]
    unknowns: Vec<Unknown3>,
}

/// The unknowns of `ModelStructure`; only the outputs matter to a co-simulation master.
#[derive(Debug, Deserialize)]
#[allow(dead_code)]
enum Unknown3 {
    Output(Dep3),
    ContinuousStateDerivative(Dep3),
    ClockedState(Dep3),
    InitialUnknown(Dep3),
    EventIndicator(Dep3),
}

#[derive(Debug, Deserialize)]
struct Dep3 {
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
}

fn default_causality() -> String {
    "local".into()
}

/// Parses an FMI 3.0 model description.
pub fn parse3(xml: &str) -> Result<ModelDescription, String> {
    let md: Md3 =
        quick_xml::de::from_str(xml).map_err(|e| format!("modelDescription.xml (FMI 3.0): {e}"))?;
    let mut vars = Vec::new();
    let mut unsupported = Vec::new();
    for v in md.model_variables.vars {
        let (kind, t) = v.split();
        let len = array_len(&t, kind, &mut unsupported)?;
        if !matches!(kind, "Float64" | "Int32" | "Boolean" | "String") {
            unsupported.push(format!("{} ({kind})", t.name));
            continue;
        }
        if len == 0 {
            continue;
        }
        vars.push(scalar_variable(t, kind, len));
    }
    let outputs = outputs(&md.model_structure, &vars);
    Ok(ModelDescription {
        fmi_version: md.fmi_version,
        model_name: md.model_name,
        guid: md.token,
        description: md.description,
        generation_tool: md.generation_tool,
        co_simulation: md.co_simulation,
        default_experiment: md.default_experiment,
        model_variables: ModelVariablesXml { vars },
        model_structure: ModelStructureXml {
            outputs: UnknownsXml { unknowns: outputs },
        },
        unsupported,
    })
}

impl Var3 {
    /// The element name and its attributes.
    fn split(self) -> (&'static str, Typed3) {
        match self {
            Var3::Float64(t) => ("Float64", t),
            Var3::Int32(t) => ("Int32", t),
            Var3::Boolean(t) => ("Boolean", t),
            Var3::String(t) => ("String", t),
            Var3::Float32(t) => ("Float32", t),
            Var3::Int8(t) => ("Int8", t),
            Var3::UInt8(t) => ("UInt8", t),
            Var3::Int16(t) => ("Int16", t),
            Var3::UInt16(t) => ("UInt16", t),
            Var3::UInt32(t) => ("UInt32", t),
            Var3::Int64(t) => ("Int64", t),
            Var3::UInt64(t) => ("UInt64", t),
            Var3::Binary(t) => ("Binary", t),
            Var3::Enumeration(t) => ("Enumeration", t),
            Var3::Clock(t) => ("Clock", t),
        }
    }
}

/// The number of scalars of variable `t` (1 for a scalar, the product of the `<Dimension>`
/// starts for an array); 0, with a line in `unsupported`, for an array sized by a structural
/// parameter (FMI 3.0 section 2.4.7.3), which the importer does not resolve.
fn array_len(t: &Typed3, kind: &str, unsupported: &mut Vec<String>) -> Result<usize, String> {
    let mut len = 1usize;
    for d in &t.dimensions {
        match (d.start, d.value_reference) {
            (Some(n), _) => len *= n,
            (None, Some(vr)) => {
                unsupported.push(format!(
                    "{} ({kind} array sized by structural parameter {vr})",
                    t.name
                ));
                len = 0;
            }
            (None, None) => {
                return Err(format!(
                    "modelDescription.xml: variable '{}': a Dimension has neither start nor valueReference",
                    t.name
                ))
            }
        }
    }
    Ok(len)
}

/// Variable `t` of a transferable `kind` in the FMI 2.0 shape: `Float64` as Real, `Int32` as
/// Integer; a String's `<Start>` values joined by spaces; the variability defaulting as FMI 3.0
/// says (continuous for floats, discrete otherwise).
fn scalar_variable(t: Typed3, kind: &str, len: usize) -> ScalarVariableXml {
    let start = if kind == "String" {
        (!t.string_starts.is_empty()).then(|| {
            t.string_starts
                .iter()
                .map(|s| s.value.clone())
                .collect::<Vec<_>>()
                .join(" ")
        })
    } else {
        t.start.clone()
    };
    let typed = Some(TypeXml {
        start,
        unit: t.unit.clone(),
    });
    let variability = t.variability.clone().unwrap_or_else(|| {
        if kind == "Float64" {
            "continuous".into()
        } else {
            "discrete".into()
        }
    });
    ScalarVariableXml {
        name: t.name,
        value_reference: t.value_reference,
        causality: t.causality,
        variability,
        description: t.description,
        real: (kind == "Float64").then(|| typed.clone()).flatten(),
        integer: (kind == "Int32").then(|| typed.clone()).flatten(),
        boolean: (kind == "Boolean").then(|| typed.clone()).flatten(),
        string: (kind == "String").then(|| typed.clone()).flatten(),
        enumeration: None,
        array_len: (!t.dimensions.is_empty()).then_some(len),
    }
}

/// The outputs of `ModelStructure` as FMI 2.0 unknowns: 1-based indices into `vars`, the
/// dependencies too; outputs and dependencies of types the importer does not transfer dropped.
fn outputs(structure: &Structure3, vars: &[ScalarVariableXml]) -> Vec<UnknownXml> {
    let index_of = |vr: u32| vars.iter().position(|v| v.value_reference == vr);
    let mut outputs = Vec::new();
    for u in &structure.unknowns {
        let Unknown3::Output(d) = u else { continue };
        let Some(i) = index_of(d.value_reference) else {
            continue; // an output of a type the importer does not transfer
        };
        // dependencies on variables of types the importer does not transfer are dropped: they
        // are no inputs a master could feed through
        let dependencies = d.dependencies.as_ref().map(|deps| {
            deps.split_whitespace()
                .filter_map(|x| x.parse::<u32>().ok().and_then(index_of))
                .map(|k| (k + 1).to_string())
                .collect::<Vec<_>>()
                .join(" ")
        });
        outputs.push(UnknownXml {
            index: i + 1,
            dependencies,
        });
    }
    outputs
}
