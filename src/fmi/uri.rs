//! `fmuResourceLocation`: a `file` URI (RFC 8089), percent-encoded (FMI 2.0 section 2.1.6).

use std::path::PathBuf;

/// Parses `file:///abs/path`, `file://localhost/abs/path` or `file:/abs/path` into a path,
/// decoding `%XX` escapes. Any other scheme or host, or a malformed escape, is an error.
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("resource location '{uri}' is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // authority: empty or "localhost"
        let slash = after.find('/').unwrap_or(after.len());
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location '{uri}' names host '{host}'; only local files are supported"
            ));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location '{uri}' is not an absolute path"));
    }
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok());
            let val = hex.and_then(|h| u8::from_str_radix(h, 16).ok());
            match val {
                Some(v) => out.push(v),
                None => {
                    return Err(format!(
                        "resource location '{uri}' has a malformed %-escape at byte {i}"
                    ))
                }
            }
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    use std::os::unix::ffi::OsStringExt;
    Ok(PathBuf::from(std::ffi::OsString::from_vec(out)))
}

/// The inverse, for importers: percent-encodes everything but unreserved characters and `/`.
pub fn path_to_file_uri(path: &std::path::Path) -> String {
    use std::os::unix::ffi::OsStrExt;
    let mut s = String::from("file://");
    for &b in path.as_os_str().as_bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forms_of_file_uris() {
        assert_eq!(
            file_uri_to_path("file:///tmp/a%20b/res/").unwrap(),
            PathBuf::from("/tmp/a b/res/")
        );
        assert_eq!(
            file_uri_to_path("file://localhost/x").unwrap(),
            PathBuf::from("/x")
        );
        assert_eq!(
            file_uri_to_path("file:/x/y").unwrap(),
            PathBuf::from("/x/y")
        );
        assert_eq!(
            file_uri_to_path("file:///a%25b").unwrap(),
            PathBuf::from("/a%b")
        );
        assert!(file_uri_to_path("http://x/y").is_err());
        assert!(file_uri_to_path("file://server/share").is_err());
        assert!(file_uri_to_path("file:///bad%2").is_err());
        assert!(file_uri_to_path("file:///bad%zz").is_err());
        assert!(file_uri_to_path("file:relative").is_err());
    }

    #[test]
    fn round_trip() {
        let p = std::path::Path::new("/tmp/with space/100%/ü");
        assert_eq!(file_uri_to_path(&path_to_file_uri(p)).unwrap(), p);
    }
}
