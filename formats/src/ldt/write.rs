//! EULUMDAT writer. (Being written: see issue 2.)

use super::LdtFile;

/// Write a record as EULUMDAT text with CRLF line ends.
pub fn write(file: &LdtFile) -> String {
    let _ = file;
    String::new()
}
