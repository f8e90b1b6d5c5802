//! `render -o x.hdr` as Radiance tools read it: Radiance's own `pvalue` gives radiance
//! whose 179-fold is the analytic luminance of the isotropic floor scene.
//!
//! Radiance comes from PyPI (`pip install pyradiance==1.3.1`, binaries in the wheel) or
//! from PATH; without it the Radiance part is skipped with the reason printed.

use std::f64::consts::PI;
use std::path::PathBuf;
use std::process::Command;

use glam::DVec3;

use crate::util;

/// Radiance's bin folder and RAYPATH: PATH first, then the pyradiance wheel.
pub fn radiance_bin() -> Result<(PathBuf, String), String> {
    if let Ok(o) = Command::new("sh")
        .args(["-c", "command -v pvalue"])
        .output()
        && o.status.success()
    {
        let p = PathBuf::from(String::from_utf8_lossy(&o.stdout).trim());
        if let Some(dir) = p.parent() {
            return Ok((
                dir.to_path_buf(),
                std::env::var("RAYPATH").unwrap_or_default(),
            ));
        }
    }
    let o = Command::new("python3")
        .args([
            "-c",
            "import pyradiance, os; print(os.path.dirname(pyradiance.__file__))",
        ])
        .output()
        .map_err(|e| format!("no pvalue on PATH and no python3 ({e})"))?;
    if !o.status.success() {
        return Err(format!(
            "no pvalue on PATH and pyradiance is not installed ({})",
            String::from_utf8_lossy(&o.stderr).trim()
        ));
    }
    let root = PathBuf::from(String::from_utf8_lossy(&o.stdout).trim());
    let bin = root.join("bin");
    if !bin.join("pvalue").exists() {
        return Err(format!(
            "pyradiance has no {}",
            bin.join("pvalue").display()
        ));
    }
    Ok((bin, format!(".:{}", root.join("lib").display())))
}

/// Radiance's bin folder and RAYPATH, or `None` after printing why the test is skipped.
fn radiance_or_skip() -> Option<(PathBuf, String)> {
    match radiance_bin() {
        Ok(b) => Some(b),
        Err(why) => {
            println!("SKIPPED: Radiance is not available: {why}");
            None
        }
    }
}

/// The pixels checked and their analytic luminance, cd/m^2: rho I cos / (pi d^2) for the
/// 1000 cd isotropic source 2 m over the floor of reflectance 0.5.
fn analytic_pixels() -> Vec<(u32, u32, f64)> {
    let view = crate::render::floor_camera().view().unwrap();
    let src = DVec3::new(3.0, 3.0, 2.0);
    crate::render::FLOOR_PIXELS
        .into_iter()
        .map(|(x, y)| {
            let d = view.ray_dir(f64::from(x) + 0.5, f64::from(y) + 0.5);
            let p = view.eye + d * (-view.eye.z / d.z);
            let d2 = (src - p).length_squared();
            (x, y, 0.5 * 1000.0 * (2.0 / d2.sqrt()) / d2 / PI)
        })
        .collect()
}

fn render(dir: &std::path::Path, name: &str, extra: &[&str]) -> PathBuf {
    let scene = util::fixture("render/isotropic_floor.toml");
    let out = dir.join(name);
    let mut args = vec![
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--quiet",
    ];
    args.extend_from_slice(extra);
    let o = util::candela_in(dir, &args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

#[test]
fn hdr_header_states_radiance_units_and_cd_option_keeps_the_old_format() {
    let dir = util::test_dir("hdr_header");
    let rad = std::fs::read(render(&dir, "r.hdr", &[])).unwrap();
    let head = String::from_utf8_lossy(&rad[..400.min(rad.len())]);
    assert!(
        head.contains("EXPOSURE=1\n") && head.contains("PRIMARIES= 0.6400"),
        "{head}"
    );
    assert!(head.contains("cd/m^2 / 179"), "{head}");
    let cd = render(&dir, "c.hdr", &["--hdr-units", "cd"]);
    let cd_head = String::from_utf8_lossy(&std::fs::read(&cd).unwrap()[..80]).into_owned();
    assert!(!cd_head.contains("EXPOSURE"), "{cd_head}");
    // The same light in both: the cd file holds 179 times the radiance file's values.
    // The image crate decodes a mantissa m as m 2^(e-136), Radiance as (m + 0.5) 2^(e-136):
    // decoded the Radiance way, each file is within 0.39 % of the value written.
    let r = image::load_from_memory(&rad).unwrap().to_rgb32f();
    let c = image::open(&cd).unwrap().to_rgb32f();
    for (x, y, want) in analytic_pixels() {
        let (a, b) = (
            r.get_pixel(x, y)[1] as f64 * 179.0,
            c.get_pixel(x, y)[1] as f64,
        );
        assert!((a - b).abs() / b < 0.012, "pixel {x},{y}: {a} vs {b}");
        assert!(
            (b - want).abs() / want < 0.01,
            "pixel {x},{y}: {b} vs {want}"
        );
    }
    let o = util::candela_in(
        &dir,
        &["render", "x.toml", "-o", "x.hdr", "--hdr-units", "lm"],
    );
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn pvalue_reads_the_analytic_luminance_from_the_hdr() {
    let Some((bin, raypath)) = radiance_or_skip() else {
        return;
    };
    let dir = util::test_dir("hdr_pvalue");
    let hdr = render(&dir, "floor.hdr", &[]);
    let o = Command::new(bin.join("pvalue"))
        .args(["-h", "-H", "-o", "-b", "-d"])
        .arg(&hdr)
        .env("RAYPATH", raypath)
        .output()
        .expect("run pvalue");
    assert!(
        o.status.success(),
        "pvalue: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let values: Vec<f64> = String::from_utf8_lossy(&o.stdout)
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(values.len(), 240 * 180, "one brightness per pixel");
    let mut worst: f64 = 0.0;
    for (x, y, want) in analytic_pixels() {
        // pvalue lists scanlines in file order, top row first.
        let got = 179.0 * values[(y * 240 + x) as usize];
        let rel = (got - want).abs() / want;
        worst = worst.max(rel);
        assert!(
            rel < 0.005,
            "pixel {x},{y}: 179 x pvalue = {got} vs {want} cd/m^2"
        );
    }
    println!(
        "179 x pvalue against the analytic luminance: worst {:.4} %",
        100.0 * worst
    );
}

/// The `VIEW=` line is the camera's: Radiance's `vwrays`, reading the view from the
/// picture, sends each pixel's ray where candela's camera looked.
#[test]
fn vwrays_reads_the_camera_from_the_hdr_view_line() {
    let Some((bin, raypath)) = radiance_or_skip() else {
        return;
    };
    let dir = util::test_dir("hdr_view");
    let hdr = render(&dir, "floor.hdr", &[]);
    let o = Command::new(bin.join("vwrays"))
        .args(["-x", "240", "-y", "180", "-pa", "0", "-pj", "0", "-vf"])
        .arg(&hdr)
        .env("RAYPATH", raypath)
        .output()
        .expect("run vwrays");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rays: Vec<f64> = String::from_utf8_lossy(&o.stdout)
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(rays.len(), 240 * 180 * 6, "one ray per pixel");
    let view = crate::render::floor_camera().view().unwrap();
    for (x, y) in [(0u32, 0u32), (120, 90), (239, 0), (30, 150), (239, 179)] {
        let k = 6 * (y * 240 + x) as usize;
        let origin = DVec3::new(rays[k], rays[k + 1], rays[k + 2]);
        let dir = DVec3::new(rays[k + 3], rays[k + 4], rays[k + 5]).normalize();
        let want = view.ray_dir(f64::from(x) + 0.5, f64::from(y) + 0.5);
        assert!(
            (origin - view.eye).length() < 1e-5,
            "pixel {x},{y}: {origin}"
        );
        assert!(
            (dir - want).length() < 1e-4,
            "pixel {x},{y}: vwrays {dir}, candela {want}"
        );
    }
}
