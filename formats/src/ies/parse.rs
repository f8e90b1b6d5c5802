//! IES reader. (Being written: see issue 2.)

use super::{IesFile, TiltData};
use crate::diag::{ParseError, Parsed, Pos};

/// Read an IES file from its bytes.
pub fn parse(bytes: &[u8]) -> Result<Parsed<IesFile>, ParseError> {
    let _ = bytes;
    Err(ParseError::new(Pos::new(1, 1), "IES reader not built yet"))
}

/// Read a separate TILT file (the four TILT records, as after `TILT=INCLUDE`).
pub fn parse_tilt_file(bytes: &[u8]) -> Result<Parsed<TiltData>, ParseError> {
    let _ = bytes;
    Err(ParseError::new(Pos::new(1, 1), "TILT reader not built yet"))
}
