//! `modelDescription.xml` generated from a model's [`ModelInfo`] (FMI 2.0 section 2.2).
//!
//! Serialised with serde and quick-xml; element order follows the schema
//! (`fmi2ModelDescription.xsd`): CoSimulation, UnitDefinitions, LogCategories,
//! DefaultExperiment, ModelVariables, ModelStructure.

use crate::fmi::model::{
    Causality, Initial, ModelInfo, Start, VarType, Variability, Variable, LOG_CATEGORIES, UNITS,
};
use crate::fmi::FmiVersion;
use serde::Serialize;

pub const GENERATION_TOOL: &str = concat!("cluster-lpv ", env!("CARGO_PKG_VERSION"));

/// The document element of either version's model description (FMI 2.0 section 2.2.1, FMI 3.0
/// section 2.4.1): the attributes both have, the one naming the content hash in the version's
/// word (`guid`, `instantiationToken`), then the elements in the schema's order; what differs
/// inside an element (`CoSimulation`, the variables, `ModelStructure`) is the version's own type.
#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
pub(super) struct Md<Cs, Vars, Structure> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid", skip_serializing_if = "Option::is_none")]
    guid: Option<String>,
    #[serde(
        rename = "@instantiationToken",
        skip_serializing_if = "Option::is_none"
    )]
    token: Option<String>,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@generationTool")]
    generation_tool: &'static str,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    /// FMI 2.0 only (FMI 3.0 lists event indicators in `ModelStructure`).
    #[serde(
        rename = "@numberOfEventIndicators",
        skip_serializing_if = "Option::is_none"
    )]
    event_indicators: Option<u32>,
    #[serde(rename = "CoSimulation")]
    co_simulation: Cs,
    /// Omitted when no variable has a unit: the schema wants at least one `Unit` inside.
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    units: Option<Units>,
    #[serde(rename = "LogCategories")]
    log_categories: LogCats,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefExp,
    #[serde(rename = "ModelVariables")]
    model_variables: Vars,
    #[serde(rename = "ModelStructure")]
    model_structure: Structure,
}

impl<Cs: Serialize, Vars: Serialize, Structure: Serialize> Md<Cs, Vars, Structure> {
    /// The model description of `info` in `version`, with the units `used` and the version's
    /// elements; its text is [`Md::text`].
    pub(super) fn new(
        info: &ModelInfo,
        version: FmiVersion,
        used: &std::collections::BTreeSet<&str>,
        (co_simulation, model_variables, model_structure): (Cs, Vars, Structure),
    ) -> Self {
        let fmi2 = version == FmiVersion::Fmi2;
        Md {
            fmi_version: if fmi2 { "2.0" } else { "3.0" },
            model_name: info.model_name.clone(),
            guid: fmi2.then(|| info.guid()),
            token: (!fmi2).then(|| info.guid()),
            description: info.description.clone(),
            generation_tool: GENERATION_TOOL,
            naming: "structured",
            event_indicators: fmi2.then_some(0),
            co_simulation,
            units: units_xml(used),
            log_categories: log_categories(),
            default_experiment: default_experiment(info),
            model_variables,
            model_structure,
        }
    }

    /// The text: the XML declaration, the document indented by two spaces.
    pub(super) fn text(&self) -> String {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::new(&mut body);
        ser.indent(' ', 2);
        self.serialize(ser).expect("model description serialises");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }
}

#[derive(Serialize)]
struct Cs {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
    /// The C sources under `sources/` (a source FMU); absent otherwise.
    #[serde(rename = "SourceFiles", skip_serializing_if = "Option::is_none")]
    source_files: Option<SourceFiles>,
}

#[derive(Serialize)]
struct SourceFiles {
    #[serde(rename = "File")]
    file: Vec<SourceFile>,
}

#[derive(Serialize)]
struct SourceFile {
    #[serde(rename = "@name")]
    name: String,
}

#[derive(Serialize)]
pub(super) struct Units {
    #[serde(rename = "Unit")]
    unit: Vec<UnitXml>,
}

#[derive(Serialize)]
pub(super) struct UnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
}

#[derive(Serialize)]
pub(super) struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

#[derive(Serialize)]
pub(super) struct LogCats {
    #[serde(rename = "Category")]
    category: Vec<Cat>,
}

#[derive(Serialize)]
pub(super) struct Cat {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
pub(super) struct DefExp {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stopTime")]
    stop_time: f64,
    #[serde(rename = "@tolerance", skip_serializing_if = "Option::is_none")]
    tolerance: Option<f64>,
    #[serde(rename = "@stepSize")]
    step_size: f64,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    vars: Vec<Sv>,
}

/// The attributes a variable has in both versions, first in its element: name, value
/// reference, description, causality, variability, initial (FMI 2.0 section 2.2.7, FMI 3.0
/// section 2.4.7).
#[derive(Serialize)]
pub(super) struct VarHead {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "@valueReference")]
    pub(super) vr: u32,
    #[serde(rename = "@description")]
    pub(super) description: String,
    #[serde(rename = "@causality")]
    pub(super) causality: &'static str,
    #[serde(rename = "@variability")]
    pub(super) variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    pub(super) initial: Option<&'static str>,
}

impl VarHead {
    /// The attributes of table variable `v`, named `name` with value reference `vr` and
    /// `description` (the version's numbering and words).
    pub(super) fn of(v: &Variable, name: &str, vr: u32, description: String) -> Self {
        VarHead {
            name: name.to_string(),
            vr,
            description,
            causality: causality(v.causality),
            variability: variability(v.variability),
            initial: v.initial.map(initial),
        }
    }
}

#[derive(Serialize)]
struct Sv {
    #[serde(flatten)]
    head: VarHead,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<RealXml>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<StartOnly<i32>>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<StartOnly<bool>>,
    #[serde(rename = "String", skip_serializing_if = "Option::is_none")]
    string: Option<StartOnly<String>>,
}

#[derive(Serialize)]
struct RealXml {
    #[serde(flatten)]
    range: Range,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<f64>,
}

/// A variable's unit and range: the same attributes in both versions (FMI 2.0 on `<Real>`,
/// FMI 3.0 on the variable's element).
#[derive(Serialize)]
pub(super) struct Range {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    pub(super) unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    pub(super) min: Option<f64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    pub(super) max: Option<f64>,
}

impl Range {
    /// The unit and range of table variable `v`.
    pub(super) fn of(v: &Variable) -> Self {
        Range {
            unit: v.unit,
            min: v.min,
            max: v.max,
        }
    }
}

#[derive(Serialize)]
struct StartOnly<T> {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<T>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    outputs: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    initial_unknowns: Option<Unknowns>,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknown: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies")]
    dependencies: String,
}

pub(super) fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

pub(super) fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(super) fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn scalar(v: &Variable) -> Sv {
    let mut sv = Sv {
        head: VarHead::of(v, &v.name, v.vr, v.description.clone()),
        real: None,
        integer: None,
        boolean: None,
        string: None,
    };
    match (v.vtype, &v.start) {
        (VarType::Real, s) => {
            sv.real = Some(RealXml {
                range: Range::of(v),
                start: match s {
                    Some(Start::Real(x)) => Some(*x),
                    _ => None,
                },
            })
        }
        (VarType::Integer, s) => {
            sv.integer = Some(StartOnly {
                start: if let Some(Start::Integer(x)) = s {
                    Some(*x)
                } else {
                    None
                },
            })
        }
        (VarType::Boolean, s) => {
            sv.boolean = Some(StartOnly {
                start: if let Some(Start::Boolean(x)) = s {
                    Some(*x)
                } else {
                    None
                },
            })
        }
        (VarType::String, s) => {
            sv.string = Some(StartOnly {
                start: if let Some(Start::String(x)) = s {
                    Some(x.clone())
                } else {
                    None
                },
            })
        }
    }
    sv
}

fn deps(list: &[usize]) -> String {
    list.iter()
        .map(|i| (i + 1).to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// `UnitDefinitions` with the used units (none: omitted, the schema wants at least one).
pub(super) fn units_xml(used: &std::collections::BTreeSet<&str>) -> Option<Units> {
    (!used.is_empty()).then(|| Units {
        unit: UNITS
            .iter()
            .filter(|u| used.contains(u.name))
            .map(|u| UnitXml {
                name: u.name,
                base: BaseUnit {
                    kg: u.kg,
                    m: u.m,
                    s: u.s,
                    rad: u.rad,
                },
            })
            .collect(),
    })
}

/// `LogCategories`: the categories every model of this runtime declares.
pub(super) fn log_categories() -> LogCats {
    LogCats {
        category: LOG_CATEGORIES
            .iter()
            .map(|c| Cat {
                name: c.name,
                description: c.description,
            })
            .collect(),
    }
}

pub(super) fn default_experiment(info: &ModelInfo) -> DefExp {
    let d = &info.default_experiment;
    DefExp {
        start_time: d.start_time,
        stop_time: d.stop_time,
        tolerance: d.tolerance,
        step_size: d.step_size,
    }
}

/// The complete `modelDescription.xml` text of a model.
pub fn model_description_xml(info: &ModelInfo) -> String {
    model_description_xml_with_sources(info, &[])
}

/// The model description of a source FMU: `CoSimulation` lists `source_files` (the
/// compilation units under `sources/`) in `SourceFiles`. With none it is
/// [`model_description_xml`].
pub fn model_description_xml_with_sources(info: &ModelInfo, source_files: &[String]) -> String {
    let vars = info.variables.variables();
    let used_units: std::collections::BTreeSet<&str> = vars.iter().filter_map(|v| v.unit).collect();
    for u in &used_units {
        // A unit the description does not define would make it invalid; the tables are ours.
        assert!(
            UNITS.iter().any(|d| d.name == *u),
            "unit '{u}' is used but not defined in fmi::model::UNITS"
        );
    }
    let outputs: Vec<Unknown> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| Unknown {
            index: i + 1,
            dependencies: deps(&v.output_dependencies),
        })
        .collect();
    // FMI 2.0 section 2.2.8: InitialUnknowns lists the outputs with initial approx/calculated
    // and the calculated parameters, in the order of ModelVariables.
    let initial_unknowns: Vec<Unknown> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| is_initial_unknown(v))
        .map(|(i, v)| Unknown {
            index: i + 1,
            dependencies: deps(&v.initial_dependencies),
        })
        .collect();
    let co_simulation = Cs {
        model_identifier: info.model_identifier.clone(),
        needs_execution_tool: false,
        variable_step: info.variable_step,
        interpolate_inputs: false,
        max_output_derivative_order: 0,
        asynchronous: false,
        once_per_process: false,
        no_memory_functions: true,
        get_set_state: true,
        serialize_state: true,
        directional_derivative: false,
        source_files: (!source_files.is_empty()).then(|| SourceFiles {
            file: source_files
                .iter()
                .map(|n| SourceFile { name: n.clone() })
                .collect(),
        }),
    };
    let model_variables = ModelVariables {
        vars: vars.iter().map(scalar).collect(),
    };
    let model_structure = ModelStructure {
        outputs: (!outputs.is_empty()).then_some(Unknowns { unknown: outputs }),
        initial_unknowns: (!initial_unknowns.is_empty()).then_some(Unknowns {
            unknown: initial_unknowns,
        }),
    };
    Md::new(
        info,
        FmiVersion::Fmi2,
        &used_units,
        (co_simulation, model_variables, model_structure),
    )
    .text()
}

/// Whether a variable is an initial unknown (FMI 2.0 section 2.2.8, FMI 3.0 section 2.4.8):
/// an output with initial approx or calculated, or a calculated parameter.
pub(super) fn is_initial_unknown(v: &Variable) -> bool {
    (v.causality == Causality::Output
        && matches!(v.initial, Some(Initial::Approx) | Some(Initial::Calculated)))
        || v.causality == Causality::CalculatedParameter
}
