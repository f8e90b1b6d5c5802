//! `candela transform IN -o OUT [operations...] [--to ies|ldt|json] [--force]`.
//!
//! Operations apply in the order they are given on the command line (`--rotate 90
//! --mirror c0-c180` is not `--mirror c0-c180 --rotate 90`), so the arguments are read by
//! hand from clap's matches, where each value keeps its position. Each step is recorded in
//! the output ([`crate::photometry::transform::history`]) and reported on stderr: what it
//! did, the flux before and after, and what the user should know. A refused operation
//! (bad value, lost symmetry, planes too different to average) exits 2 and writes nothing.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Arg, ArgAction, ArgMatches, Command, value_parser};

use super::convert::Target;
use super::load::load;
use super::{CliError, Ctx};
use crate::photometry::Symmetry;
use crate::photometry::transform::{
    self, AngleRange, GridSpec, HeaderKey, MirrorPlane, Operation, Options,
};

/// The operation flags: (id, value name, help).
const OPS: [(&str, &str, &str); 10] = [
    ("flux", "LM", "Scale the intensities to this luminaire flux"),
    (
        "lamp-flux",
        "LM",
        "Set the rated lamp flux (relative photometry stays relative)",
    ),
    ("scale", "F", "Multiply every intensity by F"),
    (
        "rotate",
        "DEG",
        "Turn the C angles by DEG (counter-clockwise from above)",
    ),
    (
        "mirror",
        "PLANE",
        "Mirror the C-planes: c0-c180 or c90-c270",
    ),
    (
        "symmetrize",
        "SYM",
        "Average planes into rotational, c0-c180, c90-c270 or quadrant symmetry",
    ),
    (
        "resample",
        "C_STEP,GAMMA_STEP",
        "Move onto a grid with these steps over the file's ranges",
    ),
    (
        "grid",
        "SPEC",
        "Move onto a grid given as c=START:END:STEP,gamma=START:END:STEP",
    ),
    (
        "tilt",
        "DEG",
        "Tilt about the C0 axis (positive turns nadir towards C90)",
    ),
    (
        "set",
        "KEY=VALUE",
        "Set a header field: name, manufacturer, catalog, lamp, wattage, cct, cri, \
         luminous-length, luminous-width, luminous-height (m)",
    ),
];

/// Arguments of `candela transform`.
#[derive(Debug, Clone)]
pub struct Args {
    /// Input file (`-` for stdin).
    pub input: PathBuf,
    /// Output file (`-` for stdout).
    pub output: PathBuf,
    /// Output format (default: from the output's extension).
    pub to: Option<Target>,
    /// IES edition to write.
    pub ies_version: String,
    /// Do what would otherwise be refused.
    pub force: bool,
    /// Symmetrize's limit, % of peak.
    pub max_disagreement_pct: f64,
    /// Make depfile.
    pub depfile: Option<PathBuf>,
    /// The operations in command-line order: (flag, value).
    pub ops: Vec<(String, String)>,
}

impl clap::FromArgMatches for Args {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut ops: Vec<(usize, String, String)> = Vec::new();
        for (id, _, _) in OPS {
            if let (Some(vals), Some(idx)) = (m.get_many::<String>(id), m.indices_of(id)) {
                for (v, i) in vals.zip(idx) {
                    ops.push((i, id.to_string(), v.clone()));
                }
            }
        }
        ops.sort_by_key(|o| o.0);
        let path = |id: &str| m.get_one::<PathBuf>(id).cloned();
        Ok(Args {
            input: path("input").unwrap_or_default(),
            output: path("output").unwrap_or_default(),
            to: m.get_one::<Target>("to").copied(),
            ies_version: m
                .get_one::<String>("ies-version")
                .cloned()
                .unwrap_or_else(|| "2002".into()),
            force: m.get_flag("force"),
            max_disagreement_pct: m.get_one::<f64>("max-disagreement").copied().unwrap_or(5.0),
            depfile: path("depfile"),
            ops: ops.into_iter().map(|(_, k, v)| (k, v)).collect(),
        })
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

impl clap::Args for Args {
    fn augment_args(cmd: Command) -> Command {
        let mut cmd = cmd
            .arg(
                Arg::new("input")
                    .required(true)
                    .value_parser(value_parser!(PathBuf))
                    .help("Input file: IES, LDT or JSON (`-` for stdin)"),
            )
            .arg(
                Arg::new("output")
                    .short('o')
                    .long("output")
                    .required(true)
                    .value_parser(value_parser!(PathBuf))
                    .help("Output file (`-` for stdout)"),
            )
            .arg(
                Arg::new("to")
                    .long("to")
                    .value_parser(value_parser!(Target))
                    .help("Output format (default: from the output's extension)"),
            )
            .arg(
                Arg::new("ies-version")
                    .long("ies-version")
                    .default_value("2002")
                    .value_parser(["2002", "2019"])
                    .help("IES edition to write"),
            )
            .arg(
                Arg::new("force")
                    .long("force")
                    .action(ArgAction::SetTrue)
                    .help(
                        "Do what would be refused: store the full circle when a rotation \
                         breaks the symmetry, average planes beyond the limit, accept LOR > 1",
                    ),
            )
            .arg(
                Arg::new("max-disagreement")
                    .long("max-disagreement")
                    .value_name("PCT")
                    .default_value("5")
                    .value_parser(value_parser!(f64))
                    .help("Largest disagreement of averaged planes, % of peak, without --force"),
            )
            .arg(
                Arg::new("depfile")
                    .long("depfile")
                    .value_parser(value_parser!(PathBuf))
                    .help("Write a make depfile listing every file read"),
            );
        for (id, value_name, help) in OPS {
            cmd = cmd.arg(
                Arg::new(id)
                    .long(id)
                    .value_name(value_name)
                    .action(ArgAction::Append)
                    .allow_negative_numbers(true)
                    .help(help),
            );
        }
        cmd
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

fn number(flag: &str, v: &str) -> Result<f64, CliError> {
    v.trim()
        .parse::<f64>()
        .map_err(|_| CliError::usage(format!("--{flag} {v}: '{v}' is not a number")))
}

fn range(flag: &str, v: &str) -> Result<AngleRange, CliError> {
    let parts: Vec<&str> = v.split(':').collect();
    let bad = || {
        CliError::usage(format!(
            "--{flag}: '{v}' is not START:END:STEP in degrees (e.g. 0:360:15)"
        ))
    };
    if parts.len() != 3 {
        return Err(bad());
    }
    let n: Vec<f64> = parts
        .iter()
        .map(|p| p.trim().parse::<f64>().map_err(|_| bad()))
        .collect::<Result<_, _>>()?;
    Ok(AngleRange::Range {
        start_deg: n[0],
        end_deg: n[1],
        step_deg: n[2],
    })
}

/// One operation from its flag and value.
pub fn parse_operation(flag: &str, v: &str) -> Result<Operation, CliError> {
    let usage = |why: String| CliError::usage(format!("--{flag} {v}: {why}"));
    Ok(match flag {
        "flux" => Operation::Flux {
            lm: number(flag, v)?,
        },
        "lamp-flux" => Operation::LampFlux {
            lm: number(flag, v)?,
        },
        "scale" => Operation::Scale {
            factor: number(flag, v)?,
        },
        "rotate" => Operation::Rotate {
            deg: number(flag, v)?,
        },
        "tilt" => Operation::Tilt {
            deg: number(flag, v)?,
        },
        "mirror" => Operation::Mirror(match v.trim().to_ascii_lowercase().as_str() {
            "c0-c180" => MirrorPlane::C0C180,
            "c90-c270" => MirrorPlane::C90C270,
            _ => return Err(usage("give c0-c180 or c90-c270".into())),
        }),
        "symmetrize" => Operation::Symmetrize(match v.trim().to_ascii_lowercase().as_str() {
            "rotational" => Symmetry::Rotational,
            "c0-c180" => Symmetry::C0C180,
            "c90-c270" => Symmetry::C90C270,
            "quadrant" => Symmetry::Quadrant,
            _ => {
                return Err(usage(
                    "give rotational, c0-c180, c90-c270 or quadrant".into(),
                ));
            }
        }),
        "resample" => {
            let parts: Vec<&str> = v.split(',').collect();
            if parts.len() != 2 {
                return Err(usage(
                    "give C_STEP,GAMMA_STEP in degrees (e.g. 15,5)".into(),
                ));
            }
            Operation::Resample(GridSpec {
                c: AngleRange::Step(number(flag, parts[0])?),
                gamma: AngleRange::Step(number(flag, parts[1])?),
            })
        }
        "grid" => {
            let mut spec = GridSpec {
                c: AngleRange::Keep,
                gamma: AngleRange::Keep,
            };
            for part in v.split(',') {
                let (k, r) = part
                    .split_once('=')
                    .ok_or_else(|| usage(format!("'{part}' is not c=... or gamma=...")))?;
                match k.trim().to_ascii_lowercase().as_str() {
                    "c" => spec.c = range(flag, r)?,
                    "gamma" | "g" => spec.gamma = range(flag, r)?,
                    other => return Err(usage(format!("unknown axis '{other}': c or gamma"))),
                }
            }
            Operation::Resample(spec)
        }
        "set" => {
            let (k, value) = v
                .split_once('=')
                .ok_or_else(|| usage("give KEY=VALUE".into()))?;
            let key = HeaderKey::parse(k).ok_or_else(|| {
                let names: Vec<&str> = transform_keys();
                usage(format!("unknown key '{k}': one of {}", names.join(", ")))
            })?;
            Operation::Set {
                key,
                value: value.to_string(),
            }
        }
        _ => return Err(usage("unknown operation".into())),
    })
}

fn transform_keys() -> Vec<&'static str> {
    crate::photometry::transform::header_keys()
}

fn target_of(args: &Args) -> Result<Target, CliError> {
    if let Some(t) = args.to {
        if t == Target::Rad {
            return Err(CliError::usage(
                "transform writes IES, LDT or JSON; make a Radiance luminaire with `convert --to rad`",
            ));
        }
        return Ok(t);
    }
    let ext = args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    match ext.as_deref() {
        Some("ies") => Ok(Target::Ies),
        Some("ldt") => Ok(Target::Ldt),
        Some("json") => Ok(Target::Json),
        _ => Err(CliError::usage(format!(
            "cannot tell the output format from '{}': give --to ies|ldt|json",
            args.output.display()
        ))),
    }
}

/// Run `candela transform`.
pub fn run(args: &Args, ctx: &Ctx) -> Result<ExitCode, CliError> {
    let target = target_of(args)?;
    let ops: Vec<Operation> = args
        .ops
        .iter()
        .map(|(f, v)| parse_operation(f, v))
        .collect::<Result<_, _>>()?;
    if !(args.max_disagreement_pct.is_finite() && args.max_disagreement_pct >= 0.0) {
        return Err(CliError::usage(
            "--max-disagreement must be a number of 0 or more",
        ));
    }
    let loaded = load(&args.input)?;
    let opts = Options {
        force: args.force,
        max_disagreement_pct: args.max_disagreement_pct,
    };
    let shown = loaded.display.display().to_string();
    let (d, reports) = transform::apply_all(&loaded.distribution, &ops, &opts).map_err(|e| {
        if e.is_usage() {
            CliError::usage_in(&loaded.display, &e)
        } else {
            CliError::in_file(&loaded.display, e)
        }
    })?;
    for r in &reports {
        ctx.warn(&format!(
            "{shown}: note: {}: flux {:.6} lm -> {:.6} lm ({:+.6} %)",
            r.description,
            r.flux_before_lm,
            r.flux_after_lm,
            100.0 * r.flux_change()
        ));
        for n in &r.notes {
            ctx.warn(&format!("{shown}: note: {n}"));
        }
    }
    let (text, mut warnings) = super::convert::render(&d, target, &args.ies_version);
    warnings.splice(0..0, loaded.warnings.iter().cloned());
    super::convert::write_text(
        &args.output,
        args.depfile.as_deref(),
        &text,
        &warnings,
        &loaded,
        ctx,
    )
}
