//! Byte-level readers and writers for photometric files.
//!
//! This crate knows file syntax and nothing about light: it turns the bytes of an IES LM-63
//! file, an EULUMDAT file or a raw goniophotometer log into a record that holds exactly what
//! the file says (raw values, raw factors, raw text), and writes such records back. Physics
//! (symmetry expansion, multipliers, flux) lives in the `candela` crate.
//!
//! Every reader returns its record together with the [`Warning`]s for things that were wrong
//! but usable (a BOM, Latin-1 bytes, trailing garbage), and fails with a [`ParseError`] that
//! names the line and column of the first thing it could not use.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod diag;
pub mod gonio;
pub mod ies;
pub mod ldt;
pub mod text;

pub use diag::{ParseError, Parsed, Pos, Warning};
