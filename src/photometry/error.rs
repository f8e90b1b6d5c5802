//! Why a file's records cannot become a distribution.

use super::DistributionError;

/// A record that holds no usable distribution. The message names the field; the CLI puts
/// the file name in front (`file: error: ...`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PhotometryError {
    /// The grid or the values break a [`super::Distribution`] invariant.
    #[error(transparent)]
    Distribution(#[from] DistributionError),
    /// A header value or angle range the formats do not allow.
    #[error("{0}")]
    Invalid(String),
}

impl PhotometryError {
    /// An invalid-record error.
    pub fn invalid(message: impl Into<String>) -> Self {
        PhotometryError::Invalid(message.into())
    }
}
