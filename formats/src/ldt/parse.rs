//! EULUMDAT reader. (Being written: see issue 2.)

use super::LdtFile;
use crate::diag::{ParseError, Parsed, Pos};

/// Read an EULUMDAT file from its bytes.
pub fn parse(bytes: &[u8]) -> Result<Parsed<LdtFile>, ParseError> {
    let _ = bytes;
    Err(ParseError::new(Pos::new(1, 1), "LDT reader not built yet"))
}
