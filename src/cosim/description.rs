//! The part of an FMI 2.0 or 3.0 (read by [`super::description3`]) `modelDescription.xml` that an importer needs (variables, types,
//! start values and units, `ModelStructure` dependencies, default experiment), read with serde,
//! and the one-screen description of an FMU that `cluster-lpv info` prints.

use serde::Deserialize;
use std::fmt::Write as _;
use std::io::Read as _;
use std::path::Path;

#[derive(Debug, Clone, Deserialize)]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid", default)]
    pub guid: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
    #[serde(rename = "@generationTool")]
    pub generation_tool: Option<String>,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: Option<CoSimulationXml>,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: Option<DefaultExperimentXml>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariablesXml,
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructureXml,
    /// FMI 3.0: variables of types the importer does not transfer, as "name (type)".
    #[serde(skip)]
    pub unsupported: Vec<String>,
}

#[derive(Debug, Clone, Deserialize, Default)]
pub struct ModelStructureXml {
    #[serde(rename = "Outputs", default)]
    pub outputs: UnknownsXml,
}

#[derive(Debug, Clone, Deserialize, Default)]
pub struct UnknownsXml {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<UnknownXml>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct UnknownXml {
    /// 1-based index into ModelVariables.
    #[serde(rename = "@index")]
    pub index: usize,
    /// Absent: depends on every input (and state); empty: on none (FMI 2.0 section 2.2.8).
    #[serde(rename = "@dependencies")]
    pub dependencies: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct CoSimulationXml {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_step: bool,
}

#[derive(Debug, Clone, Deserialize)]
pub struct DefaultExperimentXml {
    #[serde(rename = "@startTime")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@stepSize")]
    pub step_size: Option<f64>,
}

#[derive(Debug, Clone, Deserialize, Default)]
pub struct ModelVariablesXml {
    #[serde(rename = "ScalarVariable", default)]
    pub vars: Vec<ScalarVariableXml>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct TypeXml {
    #[serde(rename = "@start")]
    pub start: Option<String>,
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ScalarVariableXml {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@causality", default = "default_causality")]
    pub causality: String,
    #[serde(rename = "@variability", default = "default_variability")]
    pub variability: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
    #[serde(rename = "Real")]
    pub real: Option<TypeXml>,
    #[serde(rename = "Integer")]
    pub integer: Option<TypeXml>,
    #[serde(rename = "Boolean")]
    pub boolean: Option<TypeXml>,
    #[serde(rename = "String")]
    pub string: Option<TypeXml>,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<TypeXml>,
    /// FMI 3.0 arrays: the number of elements (set and got as one value reference).
    #[serde(skip)]
    pub array_len: Option<usize>,
}

fn default_causality() -> String {
    "local".into()
}
fn default_variability() -> String {
    "continuous".into()
}

/// Base type of a scalar variable as the importer sees it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

impl ScalarVariableXml {
    pub fn base_type(&self) -> BaseType {
        if self.real.is_some() {
            BaseType::Real
        } else if self.boolean.is_some() {
            BaseType::Boolean
        } else if self.string.is_some() {
            BaseType::String
        } else {
            BaseType::Integer // Integer and Enumeration share fmi2GetInteger
        }
    }
}

impl ModelDescription {
    /// Parses an FMI 2.0 or FMI 3.0 model description (by its `fmiVersion`).
    pub fn parse(xml: &str) -> Result<Self, String> {
        #[derive(Deserialize)]
        struct Head {
            #[serde(rename = "@fmiVersion")]
            fmi_version: String,
        }
        let head: Head =
            quick_xml::de::from_str(xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
        if head.fmi_version.starts_with("3.") {
            return super::description3::parse3(xml);
        }
        quick_xml::de::from_str(xml).map_err(|e| format!("modelDescription.xml: {e}"))
    }

    /// Whether this is an FMI 3.0 description.
    pub fn is_fmi3(&self) -> bool {
        self.fmi_version.starts_with("3.")
    }
    pub fn variable(&self, name: &str) -> Option<&ScalarVariableXml> {
        self.model_variables.vars.iter().find(|v| v.name == name)
    }
    pub fn model_identifier(&self) -> Option<&str> {
        self.co_simulation
            .as_ref()
            .map(|c| c.model_identifier.as_str())
    }

    /// Whether some output depends directly on some input (direct feedthrough), from
    /// `ModelStructure/Outputs`: an output without a `dependencies` attribute, or listing an
    /// input, counts; an output missing from `Outputs` is treated as depending on everything.
    pub fn has_direct_feedthrough(&self) -> bool {
        let vars = &self.model_variables.vars;
        let inputs: std::collections::HashSet<usize> = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == "input")
            .map(|(i, _)| i + 1)
            .collect();
        if inputs.is_empty() {
            return false;
        }
        let listed: std::collections::HashMap<usize, &UnknownXml> = self
            .model_structure
            .outputs
            .unknowns
            .iter()
            .map(|u| (u.index, u))
            .collect();
        vars.iter()
            .enumerate()
            .filter(|(_, v)| v.causality == "output")
            .any(|(i, _)| match listed.get(&(i + 1)) {
                None => true,
                Some(u) => match &u.dependencies {
                    None => true,
                    Some(d) => d
                        .split_whitespace()
                        .any(|x| x.parse::<usize>().map_or(true, |k| inputs.contains(&k))),
                },
            })
    }
}

impl ModelDescription {
    /// Reads `modelDescription.xml` straight from an `.fmu` (nothing is unzipped or loaded).
    pub fn read_from_fmu(fmu: &Path) -> Result<Self, String> {
        let f =
            std::fs::File::open(fmu).map_err(|e| format!("cannot open {}: {e}", fmu.display()))?;
        let mut zip = zip::ZipArchive::new(f)
            .map_err(|e| format!("{} is not an FMU (not a zip archive: {e})", fmu.display()))?;
        let mut entry = zip.by_name("modelDescription.xml").map_err(|_| {
            format!(
                "{} is not an FMU (no modelDescription.xml at its root)",
                fmu.display()
            )
        })?;
        let mut xml = String::new();
        entry
            .read_to_string(&mut xml)
            .map_err(|e| format!("{}: modelDescription.xml: {e}", fmu.display()))?;
        Self::parse(&xml).map_err(|e| format!("{}: {e}", fmu.display()))
    }

    /// A one-screen description: model, interface, default experiment and every variable with
    /// its causality, type, variability, start value and unit (like `fmpy info`).
    pub fn summary(&self) -> String {
        let mut s = self.summary_head();
        let vars = &self.model_variables.vars;
        let _ = writeln!(s, "\nVariables ({}):", vars.len());
        if !self.unsupported.is_empty() {
            let _ = writeln!(
                s,
                "  (not transferable by this importer: {})",
                self.unsupported.join(", ")
            );
        }
        let rows: Vec<[String; 6]> = vars.iter().map(|v| self.summary_row(v)).collect();
        let head = ["name", "causality", "type", "variability", "start", "unit"];
        let mut w: Vec<usize> = head.iter().map(|h| h.len()).collect();
        for r in &rows {
            for (k, c) in r.iter().enumerate() {
                w[k] = w[k].max(c.chars().count());
            }
        }
        let line = |cells: &[&str], desc: &str| {
            let mut l = String::from("  ");
            for (k, c) in cells.iter().enumerate() {
                let _ = write!(l, "{c:<width$}  ", width = w[k]);
            }
            l.push_str(desc);
            l.trim_end().to_string()
        };
        let _ = writeln!(s, "{}", line(&head, "description"));
        for (r, v) in rows.iter().zip(vars) {
            let cells: Vec<&str> = r.iter().map(|c| c.as_str()).collect();
            let _ = writeln!(
                s,
                "{}",
                line(&cells, v.description.as_deref().unwrap_or(""))
            );
        }
        s
    }

    /// The summary's lines above the variables: model, description, GUID or token, tool,
    /// default experiment.
    fn summary_head(&self) -> String {
        let mut s = String::new();
        let kind = match &self.co_simulation {
            Some(cs) => format!("co-simulation, model identifier {}", cs.model_identifier),
            None => "no co-simulation interface".into(),
        };
        let _ = writeln!(
            s,
            "Model         {} (FMI {}, {kind})",
            self.model_name, self.fmi_version
        );
        if let Some(d) = self.description.as_deref().filter(|d| !d.is_empty()) {
            let _ = writeln!(s, "Description   {d}");
        }
        let token = if self.is_fmi3() { "Token " } else { "GUID  " };
        let _ = writeln!(s, "{token}        {}", self.guid);
        if let Some(t) = &self.generation_tool {
            let _ = writeln!(s, "Generated by  {t}");
        }
        if let Some(e) = &self.default_experiment {
            let f = |x: Option<f64>| x.map_or("-".to_string(), |v| v.to_string());
            let _ = writeln!(
                s,
                "Experiment    start {} s, stop {} s, step {} s",
                f(e.start_time),
                f(e.stop_time),
                f(e.step_size)
            );
        }
        s
    }

    /// One variable's cells in the summary: name, causality, type (in this FMI version's
    /// words, with an array's length), variability, start, unit.
    fn summary_row(&self, v: &ScalarVariableXml) -> [String; 6] {
        let t = v.type_xml();
        // FMI 3.0 names its types Float64 and Int32
        let type_name = match (self.is_fmi3(), v.type_name()) {
            (true, "Real") => "Float64",
            (true, "Integer") => "Int32",
            (_, t) => t,
        };
        [
            v.name.clone(),
            v.causality.clone(),
            match v.array_len {
                Some(n) => format!("{type_name}[{n}]"),
                None => type_name.to_string(),
            },
            v.variability.clone(),
            t.and_then(|t| t.start.clone()).unwrap_or_default(),
            t.and_then(|t| t.unit.clone()).unwrap_or_default(),
        ]
    }
}

impl ScalarVariableXml {
    /// The type element (`<Real>`, `<Integer>`, ...) with its start value and unit.
    pub fn type_xml(&self) -> Option<&TypeXml> {
        self.real
            .as_ref()
            .or(self.integer.as_ref())
            .or(self.boolean.as_ref())
            .or(self.string.as_ref())
            .or(self.enumeration.as_ref())
    }

    pub fn type_name(&self) -> &'static str {
        if self.real.is_some() {
            "Real"
        } else if self.integer.is_some() {
            "Integer"
        } else if self.boolean.is_some() {
            "Boolean"
        } else if self.string.is_some() {
            "String"
        } else if self.enumeration.is_some() {
            "Enumeration"
        } else {
            "?"
        }
    }
}
