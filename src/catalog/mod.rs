//! Catalogs: a datasheet per luminaire, an index, a CSV and JSON summaries.
//!
//! Everything here is a pure function of the sheets it is given: no clock, no absolute
//! paths, no hash-ordered maps, numbers at fixed decimals. So a rerun over unchanged
//! inputs produces the same bytes, and the CLI's atomic writer then rewrites nothing.
//! Links between pages are relative, so the folder can be moved or served anywhere.

mod datasheet_tables;
mod figures;
mod html;
pub mod manifest;
pub mod outdoor;
mod table;

pub use datasheet_tables::{DatasheetTables, tables_html, ugr_value};
pub use figures::{KeyFigures, key_figures};
pub use html::{datasheet_html, index_html};
pub use table::{catalog_csv, summary_json};

use crate::photometry::report::warning_text;
use crate::photometry::{Distribution, LuminaireInfo, Symmetry, metrics, validate};
use crate::plot::{
    Curves, DiagramTitle, PlanePair, PlotError, PlotOptions, cartesian_svg, polar_svg,
};

/// One luminaire of a catalog, with its figures and diagrams drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct Sheet {
    /// The input as shown to readers: relative to the folder it was found in.
    pub source: String,
    /// Page base name (no extension): `<page>.html`, `<page>.json`.
    pub page: String,
    /// Header data from the file.
    pub info: LuminaireInfo,
    /// The symmetry the file declared.
    pub symmetry: Symmetry,
    /// Derived figures.
    pub figures: KeyFigures,
    /// Full polar diagram, SVG.
    pub polar_svg: String,
    /// Cartesian chart, SVG.
    pub cartesian_svg: String,
    /// Small polar diagram for the index, SVG.
    pub thumbnail_svg: String,
    /// BUG rating and road type.
    pub outdoor: outdoor::OutdoorFigures,
    /// The diagrams the distribution's shape calls for (cone, isolux, isocandela).
    pub shape_diagrams: outdoor::ShapeDiagrams,
    /// The datasheet's tables: UGR, luminance, zonal lumens, CU.
    pub tables: DatasheetTables,
    /// What the reader and the consistency checks found wrong with the data
    /// (`line:column: message`), shown on the page so that a datasheet of suspect data
    /// never looks clean.
    pub warnings: Vec<String>,
}

/// An input that could not be read: it gets a row in the index's errors section.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Failure {
    /// The input as shown to readers.
    pub source: String,
    /// The whole diagnostic (`file:line:column: error: ...`).
    pub message: String,
}

/// The plane pairs a datasheet shows: one for a rotationally symmetric luminaire (the
/// second would lie on top of it), else C0-C180 and C90-C270.
pub fn default_planes(dist: &Distribution) -> Vec<PlanePair> {
    if dist.symmetry() == Symmetry::Rotational {
        vec![PlanePair::C0_C180]
    } else {
        vec![PlanePair::C0_C180, PlanePair::C90_C270]
    }
}

impl Sheet {
    /// Compute the figures and draw the diagrams of one luminaire. `reader_warnings` are
    /// the loader's; the consistency checks of [`crate::photometry::validate`] are added.
    pub fn build(
        source: String,
        page: String,
        dist: &Distribution,
        reader_warnings: &[candela_formats::Warning],
    ) -> Result<Sheet, PlotError> {
        let figures = key_figures(dist);
        let checks = validate::check(dist, &metrics(dist));
        let warnings = reader_warnings
            .iter()
            .chain(&checks)
            .map(warning_text)
            .collect();
        let info = dist.luminaire().clone();
        let mut opts = PlotOptions::for_luminaire(&info);
        opts.planes = default_planes(dist);
        opts.title = Some(DiagramTitle {
            name: display_name(&info, &source),
            flux_lm: figures.flux_lm,
        });
        let curves = Curves {
            measured: dist,
            measured_gamma_deg: dist.gamma_deg(),
            fit: None,
        };
        let polar = polar_svg(&curves, &opts);
        let cartesian = cartesian_svg(&curves, &opts)?;
        let shape_diagrams = outdoor::shape_diagrams(
            dist,
            &display_name(&info, &source),
            &opts.planes,
            &figures.beam_angle_deg[..opts.planes.len().min(2)],
        );
        opts.thumbnail = true;
        let thumbnail = polar_svg(&curves, &opts);
        Ok(Sheet {
            source,
            page,
            symmetry: dist.symmetry(),
            info,
            figures,
            polar_svg: polar,
            cartesian_svg: cartesian,
            thumbnail_svg: thumbnail,
            outdoor: outdoor::outdoor_figures(dist),
            shape_diagrams,
            tables: DatasheetTables::of(dist),
            warnings,
        })
    }

    /// The name to show: the file's, else the source file name.
    pub fn name(&self) -> String {
        display_name(&self.info, &self.source)
    }
}

fn display_name(info: &LuminaireInfo, source: &str) -> String {
    let n = info.name.trim();
    if n.is_empty() {
        source.to_string()
    } else {
        n.to_string()
    }
}

/// Page base names for a sorted list of file names: the stem with anything outside
/// `[A-Za-z0-9._-]` replaced by `_`, then `-2`, `-3`... for repeats. Repeats are found
/// case-insensitively (so pages never collide on a case-insensitive file system), and the
/// names `index` and `catalog` are kept for the catalog's own files.
pub fn page_names(sources: &[String]) -> Vec<String> {
    let mut taken: std::collections::BTreeSet<String> =
        ["index", "catalog"].iter().map(|s| s.to_string()).collect();
    let mut out = Vec::with_capacity(sources.len());
    for src in sources {
        let file = src.rsplit(['/', '\\']).next().unwrap_or(src);
        let stem = match file.rfind('.') {
            Some(i) if i > 0 => &file[..i],
            _ => file,
        };
        let mut base: String = stem
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '-' || c == '_' || c == '.' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        if base.is_empty() || base.starts_with('.') {
            base.insert(0, '_');
        }
        let mut name = base.clone();
        let mut k = 2;
        while taken.contains(&name.to_ascii_lowercase()) {
            name = format!("{base}-{k}");
            k += 1;
        }
        taken.insert(name.to_ascii_lowercase());
        out.push(name);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn page_names_are_safe_and_unique() {
        let srcs: Vec<String> = [
            "a/Down Light.ies",
            "b/down light.IES",
            "c/Down_Light.ldt",
            "index.ies",
            ".hidden.ldt",
            "x/y.z.ldt",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        assert_eq!(
            page_names(&srcs),
            vec![
                "Down_Light",
                "down_light-2",
                "Down_Light-3",
                "index-2",
                "_.hidden",
                "y.z"
            ]
        );
    }
}
