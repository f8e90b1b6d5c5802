//! IES writer. (Being written: see issue 2.)

use super::IesFile;

/// Which edition to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WriteVersion {
    /// `IESNA:LM-63-2002`.
    Lm63_2002,
    /// `IES:LM-63-2019`.
    Lm63_2019,
}

/// Write a record as IES text with CRLF line ends.
pub fn write(file: &IesFile, version: WriteVersion) -> String {
    let _ = (file, version);
    String::new()
}
