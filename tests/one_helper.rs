//! One of each helper (issue 12, item 6), checked where the copies used to differ.

use candela::formats::ldt;
use candela::photometry::{from_ldt, to_ldt};
use candela::pipeline::report::{Picture, html_report};
use candela::render::gate::{Gate, GateRule};

use crate::util::fixture;

/// The demo report escaped with its own escaper, which passed control characters and
/// apostrophes through (XML 1.0 forbids the former even escaped); now the plot's one.
#[test]
fn the_report_escapes_controls_and_apostrophes() {
    let gate = Gate::new(
        GateRule {
            histogram: Some(0.01),
            error: None,
            every: 1,
        },
        Vec::new(),
    );
    let pictures = [Picture {
        file: "a&b.png".into(),
        caption: "Bob's <room>\u{1}".into(),
    }];
    let html = html_report("T\u{7}", "intro", &pictures, &gate, &["x\u{1b}y".into()]);
    assert!(html.contains("Bob&#39;s &lt;room&gt; "), "{html}");
    assert!(html.contains("a&amp;b.png"), "{html}");
    assert!(html.contains("<li>x y</li>"), "{html}");
    assert!(
        !html
            .chars()
            .any(|c| (c as u32) < 0x20 && c != '\n' && c != '\t'),
        "{html:?}"
    );
}

/// Lamp sets are the reader's type all the way: an LDT's sets come back unchanged through
/// the distribution and the writer, every field of every set.
#[test]
fn lamp_sets_survive_read_and_write() {
    let bytes = std::fs::read(fixture("ldt/two_lamp_sets.ldt")).unwrap();
    let file = ldt::parse(&bytes).unwrap().value;
    assert_eq!(file.lamp_sets.len(), 2);
    let (d, _) = from_ldt(&file).unwrap();
    let kept = &d.details().ldt.as_ref().unwrap().lamp_sets;
    assert_eq!(kept, &file.lamp_sets);
    let (back, _) = to_ldt(&d);
    assert_eq!(back.lamp_sets, file.lamp_sets);
}
