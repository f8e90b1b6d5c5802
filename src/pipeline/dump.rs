//! `--dump DIR` and `--from DIR`: every artifact a run computed, in readable files.
//!
//! | file | stage | content |
//! |---|---|---|
//! | `luminaire-NAME.json` | photometry | the normalised distribution (photometry dump) |
//! | `luminaire-NAME-polar.svg` | photometry | polar diagram, C0-C180 and C90-C270 |
//! | `luminaire-NAME-fit.json`, `-fit-residuals.csv`, `-fit-polar.svg` | fit | Legendre fit (auto degree), residuals at the measured angles, fit over measurement |
//! | `mesh.obj`, `mesh.json` | mesh | patches (the JSON reads back exactly) |
//! | `direct.csv` | direct | `patch,object,direct_lux` |
//! | `radiosity.csv` | solve | `patch,object,area_m2,exitance_{r,g,b}_lm_m2,illuminance_lux` |
//! | `convergence.csv` | solve | the solver's log: `iteration,elapsed_s,unshot_fraction,error_estimate` |
//! | `gate.csv`, `convergence.svg` | render | the histogram gate, one row per checkpoint (see [`crate::render::gate`]) |
//! | `fingerprint.json` | all | what the dump was computed from ([`super::fingerprint`]); `--from` refuses a dump whose fingerprint differs from the scene's |
//! | `histogram.csv` | render | 256 log bins of luminance per region |
//! | `render.png`, `render.hdr` | render | tone-mapped picture; linear luminance, cd/m^2 |
//! | `falsecolor-luminance.png`, `falsecolor-illuminance.png` | render | false colour |
//!
//! `direct.csv`, `radiosity.csv` and `convergence.csv` have one schema each, whichever
//! command wrote them, with a first line naming the artifact and its version
//! ([`crate::radiosity::dump`]), so `render --from` reads a `solve --dump` and `solve --from`
//! a `render --dump`. Their numbers read back to the same bits.
//! Nothing is computed for a dump that was not asked for. The readers for `--from` are in
//! [`super::restart`].

use std::path::PathBuf;

use super::chart::convergence_svg;
use super::fingerprint::{self, Fingerprint};
use super::report::histogram_csv;
use super::stages::Outputs;
use crate::mesh::Mesh;
use crate::photometry::Distribution;
use crate::radiosity::Radiosity;
use crate::radiosity::dump as rd;
use crate::render::falsecolor::{self, Quantity};
use crate::render::gate::Gate;
use crate::render::histogram::{Histogram, RegionMask};
use crate::render::{Frame, Visibility, output, tonemap};
use crate::util::shortest as num;

/// The files of a dump, collected in memory and committed with the run's other outputs.
#[derive(Debug, Default)]
pub struct Dump {
    dir: Option<PathBuf>,
    files: Vec<(String, Vec<u8>)>,
}

/// A file name part from a luminaire name: letters, digits, `-`, `_`, `.`; others `_`.
fn safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

impl Dump {
    /// A dump into `dir`, or a no-op without one.
    pub fn new(dir: Option<PathBuf>) -> Self {
        Dump {
            dir,
            files: Vec::new(),
        }
    }
    /// Whether anything will be written.
    pub fn enabled(&self) -> bool {
        self.dir.is_some()
    }
    fn add(&mut self, name: impl Into<String>, bytes: impl Into<Vec<u8>>) {
        self.files.push((name.into(), bytes.into()));
    }
    /// File names queued so far (relative to the folder).
    pub fn paths(&self) -> impl Iterator<Item = &str> {
        self.files.iter().map(|(n, _)| n.as_str())
    }

    /// The normalised photometry and its polar diagram.
    pub fn luminaire(&mut self, name: &str, d: &Distribution) {
        if !self.enabled() {
            return;
        }
        let base = format!("luminaire-{}", safe(name));
        self.add(format!("{base}.json"), crate::photometry::dump::to_json(d));
        let curves = crate::plot::Curves {
            measured: d,
            measured_gamma_deg: d.gamma_deg(),
            fit: None,
        };
        let opts = crate::plot::PlotOptions::for_luminaire(d.luminaire());
        self.add(
            format!("{base}-polar.svg"),
            crate::plot::polar_svg(&curves, &opts),
        );
        // The polynomial fit (auto degree) with its residuals at the measured angles, and
        // the polar diagram of fit over measurement. A distribution that cannot be fitted
        // gets no fit files (the render never uses the fit; it reads the measurement).
        if let Ok((fitted, _)) =
            crate::fit::fit_distribution(d, &crate::fit::FitOptions::default(), None)
        {
            self.add(
                format!("{base}-fit.json"),
                crate::fit::json::to_json(&fitted, false),
            );
            let mut csv = String::from("c_deg,gamma_deg,measured_cd,fit_cd,residual_cd\n");
            for (i, &c) in d.c_deg().iter().enumerate() {
                for &g in d.gamma_deg() {
                    use crate::photometry::IntensityModel;
                    let m = d.plane_intensity_cd(i, g);
                    let f = fitted.intensity_cd(c, g);
                    csv.push_str(&format!(
                        "{},{},{},{},{}\n",
                        num(c),
                        num(g),
                        num(m),
                        num(f),
                        num(f - m)
                    ));
                }
            }
            self.add(format!("{base}-fit-residuals.csv"), csv);
            let curves = crate::plot::Curves {
                measured: d,
                measured_gamma_deg: d.gamma_deg(),
                fit: Some(&fitted),
            };
            self.add(
                format!("{base}-fit-polar.svg"),
                crate::plot::polar_svg(&curves, &opts),
            );
        }
    }

    /// mesh.obj and mesh.json.
    pub fn mesh(&mut self, mesh: &Mesh) {
        if !self.enabled() {
            return;
        }
        self.add("mesh.obj", crate::mesh::dump::to_obj(mesh));
        self.add("mesh.json", crate::mesh::dump::to_json(mesh));
    }

    /// direct.csv, radiosity.csv and convergence.csv: one schema each, whichever command
    /// solved ([`crate::radiosity::dump`]).
    pub fn solved(&mut self, mesh: &Mesh, r: &Radiosity) {
        if !self.enabled() {
            return;
        }
        self.add(rd::DIRECT.file, rd::direct_csv(mesh, &r.direct_lux));
        self.add(
            rd::RADIOSITY.file,
            rd::radiosity_csv(mesh, &r.exitance, &r.illuminance_lux(mesh)),
        );
        self.add(rd::CONVERGENCE.file, rd::convergence_csv(&r.log));
    }

    /// The render's gate: gate.csv (one row per checkpoint) and convergence.svg.
    pub fn gate(&mut self, gate: &Gate) {
        if !self.enabled() {
            return;
        }
        self.add("gate.csv", gate.csv());
        self.add("convergence.svg", convergence_svg(gate));
    }

    /// The pictures and histogram.csv of the final frame.
    pub fn images(&mut self, frame: &Frame, vis: &Visibility, masks: &[RegionMask]) {
        if !self.enabled() {
            return;
        }
        let (w, h) = (frame.width, frame.height);
        let (rgb, _) = tonemap::tonemap(frame, tonemap::Exposure::Auto);
        if let Ok(png) = output::png_bytes(&rgb, w, h) {
            self.add("render.png", png);
        }
        self.add(
            "render.hdr",
            output::hdr_bytes(&frame.luminance_cd_m2, w, h),
        );
        for (q, name) in [
            (Quantity::Luminance, "luminance"),
            (Quantity::Illuminance, "illuminance"),
        ] {
            let (rgb, fw, _) = falsecolor::falsecolor(frame, vis, q, None);
            if let Ok(png) = output::png_bytes(&rgb, fw, h) {
                self.add(format!("falsecolor-{name}.png"), png);
            }
        }
        let range = Histogram::fixed_range(frame);
        let hists: Vec<Histogram> = masks
            .iter()
            .map(|m| Histogram::of(frame, m, range))
            .collect();
        let names: Vec<String> = masks.iter().map(|m| m.name.clone()).collect();
        self.add("histogram.csv", histogram_csv(&names, &hists));
    }

    /// Drop queued files whose name matches.
    pub fn forget(&mut self, drop: impl Fn(&str) -> bool) {
        self.files.retain(|(n, _)| !drop(n));
    }

    /// fingerprint.json: what the dump was computed from.
    pub fn fingerprint(&mut self, f: &Fingerprint) {
        if !self.enabled() {
            return;
        }
        self.add(fingerprint::FILE, f.to_json());
    }

    /// Queue every file into `out` under the dump folder.
    pub fn commit_into(&self, out: &mut Outputs) {
        if let Some(dir) = &self.dir {
            for (name, bytes) in &self.files {
                out.add(dir.join(name), bytes.clone());
            }
        }
    }
}
