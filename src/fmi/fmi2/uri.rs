//! `fmuResourceLocation` is a URI (RFC 3986): turn it into a local path.

use std::path::PathBuf;

/// Decodes `file:` URIs: `file:///home/a%20b/res`, `file:/home/x`, `file://localhost/x`,
/// `file:///C:/Users/x` and `file:///C|/x` (Windows drive letters). Other schemes are refused.
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))
        .ok_or_else(|| format!("resource location '{uri}' is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // authority: empty or localhost
        let slash = after.find('/').unwrap_or(after.len());
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location '{uri}' names a remote host '{host}'"
            ));
        }
        &after[slash..]
    } else {
        rest
    };
    let decoded = percent_decode(path)
        .ok_or_else(|| format!("resource location '{uri}' has a malformed percent-escape"))?;
    // "/C:/x" or "/C|/x" is a Windows drive path.
    let b = decoded.as_bytes();
    if b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && (b[2] == b':' || b[2] == b'|')
    {
        let mut s = decoded[1..].to_string();
        s.replace_range(1..2, ":");
        return Ok(PathBuf::from(s));
    }
    Ok(PathBuf::from(decoded))
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_the_usual_forms() {
        assert_eq!(
            file_uri_to_path("file:///tmp/a%20b/resources").unwrap(),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(
            file_uri_to_path("file:/tmp/x").unwrap(),
            PathBuf::from("/tmp/x")
        );
        assert_eq!(
            file_uri_to_path("file://localhost/tmp/x").unwrap(),
            PathBuf::from("/tmp/x")
        );
        assert_eq!(
            file_uri_to_path("file:///C:/Users/J%C3%B6rg/res").unwrap(),
            PathBuf::from("C:/Users/Jörg/res")
        );
        assert_eq!(
            file_uri_to_path("file:///d|/x").unwrap(),
            PathBuf::from("d:/x")
        );
        assert_eq!(
            file_uri_to_path("file:///100%25/x").unwrap(),
            PathBuf::from("/100%/x")
        );
        assert!(file_uri_to_path("http://example.org/x").is_err());
        assert!(file_uri_to_path("file://server/share").is_err());
        assert!(file_uri_to_path("file:///bad%2").is_err());
        assert!(file_uri_to_path("file:///bad%zz").is_err());
    }
}
