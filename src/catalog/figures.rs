//! The key figures a datasheet shows, gathered from the photometry stage.

use crate::photometry::metrics::LobeShape;
use crate::photometry::{Distribution, Units, metrics};

/// What a datasheet and the index show about a luminaire. `None` where the file does not
/// say (no lamp flux for absolute photometry, no wattage) or a figure is undefined.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyFigures {
    /// Luminaire flux, lm.
    pub flux_lm: Option<f64>,
    /// Rated lamp flux, lm (relative photometry only).
    pub lamp_flux_lm: Option<f64>,
    /// Light output ratio: luminaire flux over lamp flux, as a fraction.
    pub lor: Option<f64>,
    /// Maximum intensity, cd.
    pub max_intensity_cd: f64,
    /// Beam angle (50 % of the plane pair's maximum) in C0-C180 and C90-C270, degrees.
    pub beam_angle_deg: [Option<f64>; 2],
    /// Field angle (10 %) in C0-C180 and C90-C270, degrees.
    pub field_angle_deg: [Option<f64>; 2],
    /// What the beam angles are (one lobe, a batwing, ...), per pair.
    pub beam_shape: [LobeShape; 2],
    /// What the field angles are, per pair.
    pub field_shape: [LobeShape; 2],
    /// Downward flux fraction.
    pub dff: Option<f64>,
    /// CIE flux code N1..N5 (N5, the LOR, is `None` for absolute photometry).
    pub cie_flux_code: [Option<i64>; 5],
    /// Input power, W.
    pub input_watts: Option<f64>,
    /// Luminaire flux per input watt, lm/W (photometric files only).
    pub efficacy_lm_per_w: Option<f64>,
    /// Radiant flux per input watt, W/W (radiometric files only).
    pub radiant_efficiency: Option<f64>,
    /// The units of every figure above: `_cd` and `_lm` are mW/sr and mW for a file that
    /// states `[_INTENSITYUNITS] mW/sr`.
    pub units: Units,
    /// Shape of the luminous opening (`point`, `rectangle`, ...).
    pub shape: &'static str,
    /// Luminous opening: length along C0, width along C90, height; metres.
    pub size_m: (f64, f64, f64),
}

/// The key figures of a distribution.
pub fn key_figures(dist: &Distribution) -> KeyFigures {
    let info = dist.luminaire();
    let lamp_flux_lm = info.lamp_flux_lm.filter(|f| f.is_finite() && *f > 0.0);
    let input_watts = info.input_watts.filter(|w| w.is_finite() && *w > 0.0);
    let m = metrics(dist);
    let finite = |x: f64| Some(x).filter(|v| v.is_finite());
    let flux_lm = finite(m.flux_lm);
    let units = Units::of(info);
    let ratio = flux_lm
        .zip(input_watts)
        .map(|(f, w)| units.flux_per_input_power_of(f, w));
    KeyFigures {
        flux_lm,
        lamp_flux_lm,
        lor: m.lor.filter(|v| v.is_finite()),
        max_intensity_cd: m.max_intensity_cd,
        beam_angle_deg: [m.beam_angle_deg.c0_c180, m.beam_angle_deg.c90_c270],
        field_angle_deg: [m.field_angle_deg.c0_c180, m.field_angle_deg.c90_c270],
        beam_shape: [m.beam_shape.c0_c180, m.beam_shape.c90_c270],
        field_shape: [m.field_shape.c0_c180, m.field_shape.c90_c270],
        dff: m.dff.filter(|v| v.is_finite()),
        cie_flux_code: m.cie_flux_code,
        input_watts,
        efficacy_lm_per_w: ratio.filter(|_| units.is_photometric()),
        radiant_efficiency: ratio.filter(|_| !units.is_photometric()),
        units,
        shape: info.luminous_shape.name(),
        size_m: info.luminous_shape.extent_m(),
    }
}

impl KeyFigures {
    /// The CIE flux code as people read it, `14 46 85 76 -`; `None` when no number is
    /// known.
    pub fn cie_flux_code_text(&self) -> Option<String> {
        let code = &self.cie_flux_code;
        code.iter().any(Option::is_some).then(|| {
            code.iter()
                .map(|n| n.map(|v| v.to_string()).unwrap_or_else(|| "-".into()))
                .collect::<Vec<_>>()
                .join(" ")
        })
    }
}
