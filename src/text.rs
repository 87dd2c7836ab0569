//! Small helpers for the text users read.

/// A TOML parse error on one line: the line number and toml's explanation, without the quoted
/// source excerpt it spans several lines with.
pub fn toml_error(text: &str, e: &toml::de::Error) -> String {
    let msg = e.message().trim().replace('\n', " ");
    match e.span() {
        Some(span) => {
            let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
            format!("line {line}: {msg}")
        }
        None => msg,
    }
}
