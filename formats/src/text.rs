//! Decoding the bytes of a text file: BOM, UTF-8 or Latin-1, line ends.
//!
//! Real photometric files are mostly ASCII, but some carry a UTF-8 BOM (ERCO ilumetrix
//! exports), Latin-1 or Windows-1252 bytes in text fields (a degree sign as 0xB0), and CRLF,
//! LF or mixed line ends. Readers decode first, then parse the decoded text.

use crate::diag::Warning;

/// Decoded text of a file and what was unusual about its bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct Decoded {
    /// The text, with a leading BOM removed. Line ends are left as they were.
    pub text: String,
    /// BOM, Latin-1 fallback, NUL bytes, mixed line ends.
    pub warnings: Vec<Warning>,
}

/// Decode bytes as UTF-8, falling back to Windows-1252/Latin-1 when they are not valid UTF-8.
pub fn decode(bytes: &[u8]) -> Decoded {
    let mut warnings = Vec::new();
    let mut body = bytes;
    if let Some(rest) = body.strip_prefix(&[0xEF, 0xBB, 0xBF]) {
        body = rest;
        warnings.push(Warning::file(
            "bom",
            "the file starts with a UTF-8 byte order mark; ignored",
        ));
    }
    let text = match std::str::from_utf8(body) {
        Ok(s) => s.to_string(),
        Err(_) => {
            warnings.push(Warning::file(
                "latin1",
                "the file is not valid UTF-8; read as Latin-1 (ISO-8859-1)",
            ));
            body.iter().map(|&b| b as char).collect()
        }
    };
    let crlf = text.matches("\r\n").count();
    let lf = text.matches('\n').count() - crlf;
    if crlf > 0 && lf > 0 {
        warnings.push(Warning::file(
            "mixed-line-ends",
            format!("the file mixes CRLF ({crlf} lines) and LF ({lf} lines) line ends"),
        ));
    }
    Decoded { text, warnings }
}

/// Split text into lines on CRLF, LF or a lone CR, keeping the byte offset where each starts.
pub fn lines(text: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let bytes = text.as_bytes();
    let mut start = 0;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'\n' => {
                out.push((start, &text[start..i]));
                start = i + 1;
            }
            b'\r' => {
                out.push((start, &text[start..i]));
                if i + 1 < bytes.len() && bytes[i + 1] == b'\n' {
                    i += 1;
                }
                start = i + 1;
            }
            _ => {}
        }
        i += 1;
    }
    if start < text.len() {
        out.push((start, &text[start..]));
    }
    out
}
