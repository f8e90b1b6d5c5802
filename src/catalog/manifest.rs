//! The catalog's manifest: the files of the output folder that candela wrote, each with a
//! hash of its bytes. A later build into the same folder removes the pages its catalog no
//! longer lists, and only those: a file candela never wrote is not in the manifest, and a
//! file someone changed since no longer matches its hash, so both are left alone.

use std::collections::{BTreeMap, BTreeSet};

/// The manifest's file name in the output folder (hidden: it is not a page).
pub const MANIFEST_NAME: &str = ".candela-manifest";

const HEADER: &str = "# candela catalog manifest 1: the files this catalog wrote \
                      (FNV-1a 64 of their bytes, file name)\n";

/// FNV-1a, 64 bits: enough to tell "still the bytes candela wrote" from "changed since";
/// it is no defence against someone forging a page.
pub fn fnv1a_64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

/// What a manifest records: file name (inside the output folder) -> hash of its bytes.
pub type Manifest = BTreeMap<String, u64>;

/// The manifest of the files written, one `hash name` line each, sorted by name.
pub fn render_manifest(files: &Manifest) -> String {
    let mut out = HEADER.to_string();
    for (name, hash) in files {
        out.push_str(&format!("{hash:016x} {name}\n"));
    }
    out
}

/// A file name the manifest may hold: a plain name in the folder itself (no separators,
/// no `..`, not the manifest). Anything else is ignored, so an edited manifest cannot
/// make a build remove a file outside the folder.
fn plain_name(name: &str) -> bool {
    !name.is_empty()
        && !name.contains(['/', '\\', '\0'])
        && name != "."
        && name != ".."
        && name != MANIFEST_NAME
}

/// Read a manifest; lines that are not `hash name` with a plain name are skipped.
pub fn parse_manifest(text: &str) -> Manifest {
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| {
            let (hash, name) = l.split_once(' ')?;
            let hash = u64::from_str_radix(hash, 16).ok()?;
            plain_name(name).then(|| (name.to_string(), hash))
        })
        .collect()
}

/// The files an earlier build wrote that this build does not: the candidates for removal.
pub fn stale(previous: &Manifest, current: &BTreeSet<String>) -> Manifest {
    previous
        .iter()
        .filter(|(name, _)| !current.contains(*name))
        .map(|(n, h)| (n.clone(), *h))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_matches_the_published_test_vectors() {
        // From the FNV reference (Fowler, Noll, Vo): "" and "a".
        assert_eq!(fnv1a_64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a_64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a_64(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn a_manifest_round_trips_and_ignores_names_outside_the_folder() {
        let m: Manifest = [
            ("a.html".to_string(), 1u64),
            ("b c.json".to_string(), u64::MAX),
        ]
        .into_iter()
        .collect();
        assert_eq!(parse_manifest(&render_manifest(&m)), m);
        let edited = "0000000000000001 ../x.html\n0000000000000001 sub/y.html\n\
                      zz a.html\n0000000000000002 ok.html\n0000000000000003 .candela-manifest\n";
        let parsed = parse_manifest(edited);
        assert_eq!(parsed.keys().collect::<Vec<_>>(), ["ok.html"]);
    }

    #[test]
    fn stale_files_are_the_previous_ones_not_written_now() {
        let prev: Manifest = [("a.html", 1), ("b.html", 2), ("index.html", 3)]
            .into_iter()
            .map(|(n, h)| (n.to_string(), h))
            .collect();
        let now: BTreeSet<String> = ["a.html", "index.html", "new.html"]
            .into_iter()
            .map(String::from)
            .collect();
        assert_eq!(
            stale(&prev, &now).into_iter().collect::<Vec<_>>(),
            [("b.html".to_string(), 2)]
        );
    }
}
