//! Warnings about the keywords a file carries: unknown ones, and those its version requires
//! or does not know.

use super::*;

pub(super) fn keyword_warnings(
    version: IesVersion,
    keywords: &[Keyword],
    lines: &[u32],
    warnings: &mut Vec<Warning>,
) {
    let has = |n: &str| keywords.iter().any(|k| k.name.eq_ignore_ascii_case(n));
    for (k, &line) in keywords.iter().zip(lines) {
        let name = k.name.as_str();
        let known = is_known_keyword(name);
        if !known && !name.starts_with('_') {
            warnings.push(Warning::at(
                Pos::new(line, 1),
                "unknown-keyword",
                format!("[{name}] is not an LM-63 keyword (user keywords start with `_`); kept"),
            ));
        }
        // LM-63-2002 requires [TEST] [TESTLAB] [ISSUEDATE] [MANUFAC] to be present, not to
        // hold a value: an empty one is legal and is what an honest writer (ours included)
        // puts when the source has none, so only other empty keywords are reported.
        let required = matches!(version, IesVersion::Lm63_2002 | IesVersion::Lm63_2019)
            && REQUIRED_2002.iter().any(|n| n.eq_ignore_ascii_case(name));
        if k.value.trim().is_empty() && !required {
            warnings.push(Warning::at(
                Pos::new(line, 1),
                "empty-keyword",
                format!("[{name}] has an empty value"),
            ));
        }
    }
    match version {
        IesVersion::Lm63_2002 | IesVersion::Lm63_2019 => {
            let missing: Vec<&str> = REQUIRED_2002.iter().copied().filter(|n| !has(n)).collect();
            if !missing.is_empty() {
                warnings.push(Warning::file(
                    "missing-keyword",
                    format!(
                        "{} requires the keywords {}; missing: {}",
                        version.name(),
                        REQUIRED_2002
                            .iter()
                            .map(|n| format!("[{n}]"))
                            .collect::<Vec<_>>()
                            .join(" "),
                        missing
                            .iter()
                            .map(|n| format!("[{n}]"))
                            .collect::<Vec<_>>()
                            .join(" ")
                    ),
                ));
            }
        }
        IesVersion::Lm63_1991 | IesVersion::Lm63_1995 => {
            let newer: Vec<(&str, u32)> = keywords
                .iter()
                .zip(lines)
                .filter(|(k, _)| {
                    KEYWORDS_SINCE_2002
                        .iter()
                        .any(|n| n.eq_ignore_ascii_case(&k.name))
                })
                .map(|(k, &l)| (k.name.as_str(), l))
                .collect();
            if let Some(&(_, line)) = newer.first() {
                warnings.push(Warning::at(
                    Pos::new(line, 1),
                    "newer-keywords",
                    format!(
                        "the file is tagged {} but uses keywords introduced in LM-63-2002: {}",
                        version.name(),
                        newer
                            .iter()
                            .map(|(n, _)| format!("[{n}]"))
                            .collect::<Vec<_>>()
                            .join(" ")
                    ),
                ));
            }
        }
        IesVersion::Lm63_1986 => {}
    }
}
