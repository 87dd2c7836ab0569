//! FMU artifacts: `modelDescription.xml` generated from a model's variable table, the
//! documentation page, and the zipped `.fmu` (byte-identical on a rebuild).

pub mod description;
pub mod documentation;
pub mod package;
pub mod runtime;

pub use description::model_description_xml;
pub use package::{write_fmu, FmuContents};
